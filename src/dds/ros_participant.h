#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/message_sink.h"
#include "io/ros2_messages.h"

namespace slipstream::dds {

/// The DDS domain ROS 2 nodes of this shell use: ROS_DOMAIN_ID (ros2/rcl domain_id.c), 0 when
/// unset. Throws InputError naming the variable for a value that is not an integer 0..232 (the
/// largest id whose RTPS ports fit 16 bits).
int DomainIdFromEnvironment();

struct ParticipantOptions {
  int domain_id = 0;
  /// The participant's name (ROS 2 uses the enclave; tools show it).
  std::string name = "slipstream";
};

/// A Fast-DDS participant that speaks ROS 2's conventions without a ROS install
/// (../shared/reference/ros2-dds-interop.md): topics `rt/<name>`, types by their mangled ROS
/// names carrying the CDR the recorder already encodes (no generated code, no type object, so
/// rmw_fastrtps and rmw_cyclonedds match by name), the QoS of each ROS profile set policy by
/// policy, UDPv4 only (no shared memory or data sharing, which break across containers and
/// versions), and an initial peer on 127.0.0.1 besides the multicast group so that discovery
/// is immediate on a host whose loopback has no multicast. Write copies; Take copies out.
class RosParticipant {
 public:
  /// Throws InputError when the participant cannot be created (a domain in use by too many).
  explicit RosParticipant(const ParticipantOptions& options);
  ~RosParticipant();
  RosParticipant(const RosParticipant&) = delete;
  RosParticipant& operator=(const RosParticipant&) = delete;

  /// A writer of `type` on ROS topic `ros_topic` (absolute); one type registration and topic per
  /// name. Throws InputError for a bad name or a topic already written with another type.
  int AddWriter(std::string_view ros_topic, const ros2::MessageType& type, QosProfile qos);
  /// `cdr` with its encapsulation header. False when DDS refused the sample.
  bool Write(int writer, const std::vector<std::uint8_t>& cdr);
  /// A reader of `type` on `ros_topic`, with the profile's QoS (reliability, durability, depth).
  int AddReader(std::string_view ros_topic, const ros2::MessageType& type, QosProfile qos);
  /// The next sample of `reader` (its CDR), waiting up to `timeout` s; nullopt when none came.
  std::optional<std::vector<std::uint8_t>> Take(int reader, double timeout);
  /// Waits up to `timeout` s until every matched reliable reader has acknowledged what `writer`
  /// wrote; false on timeout.
  bool WaitAcknowledged(int writer, double timeout);
  /// Writers matched to `reader` now.
  int MatchedWriters(int reader) const;
  /// Readers matched to `writer` now, and to any writer.
  int MatchedReaders(int writer) const;
  int MatchedReadersTotal() const;
  /// Waits (up to `timeout` s per writer) until the reliable writers' samples are acknowledged,
  /// so that the last messages reach the readers before the participant goes.
  void Flush(double timeout);

  int domain_id() const { return domain_id_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int domain_id_ = 0;
};

/// `race --ros2`: the recorder's messages published live on a RosParticipant, paced to the
/// sim time at `realtime` × wall time (0: as fast as the race runs). With `clock` it also
/// publishes /clock whenever a stamp moves the sim time on, for nodes with use_sim_time (not when
/// a Ros2Driver on the same participant publishes it already).
class DdsSink : public MessageSink {
 public:
  DdsSink(RosParticipant& participant, double realtime, bool clock = true);
  int Advertise(std::string_view topic, const ros2::MessageType& type, QosProfile qos) override;
  void Publish(int topic, double stamp, const std::vector<std::uint8_t>& cdr) override;
  /// Waits up to `timeout` s for a first subscriber of any topic; false when none came.
  bool WaitForSubscriber(double timeout) const;
  long long published() const { return published_; }

 private:
  RosParticipant* participant_;
  double realtime_;
  int clock_ = -1;
  double clock_stamp_ = -1.0;
  bool started_ = false;
  std::int64_t start_ns_ = 0;
  CdrWriter clock_cdr_;
  long long published_ = 0;
};

}  // namespace slipstream::dds
