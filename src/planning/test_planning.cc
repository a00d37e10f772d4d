#include "planning/test_planning.h"

namespace slipstream::fixtures {

std::unique_ptr<OvalWithLines> MakeOvalWithLines(const OvalSpec& spec) {
  Track track = OvalTrack(spec);
  RaceLines lines = BuildRaceLines(track, SpeedProfileParams{}, 1.93, {});
  return std::make_unique<OvalWithLines>(OvalWithLines{std::move(track), std::move(lines)});
}

msgs::Odometry CarOnTrack(const Track& track, double stamp, double s, double d, double speed) {
  msgs::Odometry o;
  o.stamp = stamp;
  const Vec2 p = track.ToMap(s, d);
  o.x = p.x;
  o.y = p.y;
  o.yaw = track.Heading(s);
  o.linear_x = speed;
  return o;
}

}  // namespace slipstream::fixtures
