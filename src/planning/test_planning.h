#pragma once

#include <memory>

#include "msgs/odometry.h"
#include "planning/race_lines.h"
#include "track/test_tracks.h"

namespace slipstream::fixtures {

/// A test oval (track/test_tracks.h) with the planner's four lines for the default car limits
/// (`BuildRaceLines`, 1.93 m wide): what the planner tests plan on. Heap-held, so that `lines`'
/// users may keep pointers into `track`.
struct OvalWithLines {
  Track track;
  RaceLines lines;
};
std::unique_ptr<OvalWithLines> MakeOvalWithLines(const OvalSpec& spec);

/// The car at (s, d) on `track` at `stamp`, heading along it at `speed`.
msgs::Odometry CarOnTrack(const Track& track, double stamp, double s, double d, double speed);

}  // namespace slipstream::fixtures
