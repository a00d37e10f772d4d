#pragma once

#include "track/lanelet2_map.h"
#include "track/track.h"

namespace slipstream {

/// Path of the race's Lanelet2 map inside the embedded data.
inline constexpr const char* kImsMapDataPath = "maps/aichallenge2021/IndianapolisMotorSpeedway.osm";

/// The built-in default track: the 2021 race's own IMS map, from the embedded data, in the frame of
/// the competition's NPC paths (AiChallenge2021MapOptions).
Track LoadBuiltinImsTrack(const TrackBuildOptions& build = {});

/// The same track with the default build options, built once per process (the embedded map never
/// changes): the races of a sweep worker, or of one Python process, share it. Thread-safe.
const Track& BuiltinImsTrack();

}  // namespace slipstream
