#pragma once

#include <vector>

namespace slipstream::msgs {

/// autoware_auto_planning_msgs/TrajectoryPoint, in the plane.
struct TrajectoryPoint {
  double x = 0.0;  ///< m, map frame
  double y = 0.0;
  double yaw = 0.0;           ///< rad, ENU
  double curvature = 0.0;     ///< 1/m, > 0 turning left
  double speed = 0.0;         ///< m/s, longitudinal_velocity_mps
  double acceleration = 0.0;  ///< m/s², acceleration_mps2
  /// rad, the road's bank under the point (raceline/speed_profile.h LinePoint's sign). Not in
  /// Autoware's message: the planner hands it to the controller in-process, whose grip bounds on a
  /// banked turn need it.
  double banking = 0.0;
};

/// autoware_auto_planning_msgs/Trajectory: points 1 m apart ahead of the ego, the first one at
/// (or just behind) the ego's foot point.
struct Trajectory {
  double stamp = 0.0;    ///< s
  double spacing = 1.0;  ///< m between points
  std::vector<TrajectoryPoint> points;
};

}  // namespace slipstream::msgs
