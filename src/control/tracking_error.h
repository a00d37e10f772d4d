#pragma once

#include "geometry/vec2.h"
#include "msgs/trajectory.h"

namespace slipstream {

/// Where the car is against the trajectory it was given.
struct TrackingError {
  double lateral = 0.0;        ///< m from the path, > 0 to the left of its direction of travel
  double planned_speed = 0.0;  ///< m/s, the trajectory's speed at the car's foot point
  double planned_yaw = 0.0;    ///< rad, the trajectory's heading there
};

/// The car's signed distance from the polyline through the trajectory's first 21 points (its foot
/// point on the nearest segment) and the planned speed there, interpolated. No points: zeros; one:
/// its speed.
TrackingError TrackingErrorOf(const msgs::Trajectory& trajectory, const Vec2& base);

}  // namespace slipstream
