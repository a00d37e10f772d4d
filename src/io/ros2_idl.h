#pragma once

#include <string>
#include <vector>

#include "io/ros2_messages.h"

namespace slipstream::ros2 {

/// OMG IDL 4 for `types` and every type they use, each struct once and after the structs it
/// contains, for a DDS peer that has no ROS 2 (a Cyclone DDS test subscriber, a plain Fast-DDS
/// node). It is generated from the same .msg texts the MCAP schemas carry, so the log, the live
/// topics and a peer's decoder cannot disagree on a field.
///
/// The layout is the one DDS registers ROS 2 types by (../shared/reference/ros2-dds-interop.md
/// §2): `pkg/msg/Name` becomes `module pkg { module msg { module dds_ { struct Name_ {...}; }; };
/// };`, whose scoped name is the type name rmw_fastrtps and rmw_cyclonedds put on the wire, so a
/// generator without a ROS option (Cyclone's idlc) matches ROS 2 endpoints. Fields map as
/// rosidl_adapter maps them: bool → boolean, byte → octet, char → uint8, float32 → float,
/// float64 → double, `string<=N` → `string<N>`, `T[N]` → a member declarator `T name[N]`, `T[]` →
/// `sequence<T>`, `T[<=N]` → `sequence<T, N>`. Constants are left out (they never travel) and so
/// are default values (CDR carries every field). Extensibility is @final, as ROS 2's XCDR1 wire
/// format needs. Throws InputError for a definition line it cannot read.
std::string DdsIdl(const std::vector<MessageType>& types);

}  // namespace slipstream::ros2
