#pragma once

#include <span>
#include <string>
#include <vector>

#include "msgs/trajectory.h"
#include "raceline/speed_profile.h"
#include "track/track.h"

namespace slipstream {

/// A closed line to drive (a lane or the optimized raceline) with its speed profile, every metre.
struct LanePath {
  std::string name;
  std::vector<msgs::TrajectoryPoint> points;  ///< closed: the last joins the first
  std::vector<double> track_s;                ///< centerline s beside each point
  std::vector<double> track_d;  ///< m, each point's offset from the centerline (left > 0)
  double spacing = 1.0;
  double lap_time = 0.0;  ///< of the speed profile
};

struct LanePathOptions {
  /// The profile is computed with the tires' friction times this: cornering headroom for what the
  /// point-mass profile does not know (load transfer, per-axle saturation, the controller's
  /// tracking error) while the straights still reach the top speed.
  double grip_scale = 0.8;
  /// The planned speed is the profile's times this.
  double speed_scale = 1.0;
};

/// Evaluates the line through `points` (EvaluateLine, 1 m spacing) and keeps it as a path. Throws
/// InputError when the line is not drivable (off the track, infeasible).
LanePath MakeLanePath(const Track& track, std::string name, std::span<const Vec2> points,
                      const SpeedProfileParams& profile, const LanePathOptions& options = {});

/// Index of the path point nearest `p`, searched around `hint` (any index; pass −1 for a global
/// search).
std::size_t NearestPathIndex(const LanePath& path, const Vec2& p, long hint);

}  // namespace slipstream
