#include "control/pure_pursuit.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/angles.h"

namespace slipstream {

std::string Validate(const PurePursuitParams& p) {
  if (!(p.wheelbase > 0.0)) return "wheelbase: must be > 0 m";
  if (!(p.lookahead_time > 0.0 && p.lookahead_time <= 10.0)) {
    return "lookahead_time: must be in (0, 10] s";
  }
  if (!(p.min_lookahead > 0.0 && p.min_lookahead <= 500.0)) {
    return "min_lookahead: must be in (0, 500] m";
  }
  if (!(p.speed_gain >= 0.0)) return "speed_gain: must be >= 0";
  if (!(p.integral_gain >= 0.0)) return "integral_gain: must be >= 0";
  if (!(p.max_acceleration > 0.0)) return "max_acceleration: must be > 0 m/s²";
  if (!(p.min_acceleration < 0.0)) return "min_acceleration: must be < 0 m/s²";
  if (!(p.max_steering > 0.0)) return "max_steering: must be > 0 rad";
  return {};
}

msgs::ControlCommand PurePursuit(const msgs::Odometry& odom, const msgs::Trajectory& traj,
                                 const PurePursuitParams& p, PurePursuitState& state) {
  msgs::ControlCommand command;
  command.stamp = odom.stamp;
  if (traj.points.empty()) {
    command.acceleration = p.min_acceleration;
    return command;
  }
  const double v = std::max(0.0, odom.linear_x);
  const double lookahead = std::max(p.min_lookahead, v * p.lookahead_time);
  // The first point at least one lookahead away (the trajectory starts at the ego).
  const msgs::TrajectoryPoint* target = &traj.points.back();
  const msgs::TrajectoryPoint* nearest = &traj.points.front();
  double nearest_d2 = INFINITY;
  for (const msgs::TrajectoryPoint& q : traj.points) {
    const double d2 = (q.x - odom.x) * (q.x - odom.x) + (q.y - odom.y) * (q.y - odom.y);
    if (d2 < nearest_d2) {
      nearest_d2 = d2;
      nearest = &q;
    }
    if (d2 >= lookahead * lookahead) {
      target = &q;
      break;
    }
  }
  const double dx = target->x - odom.x, dy = target->y - odom.y;
  const double alpha = WrapAngle(std::atan2(dy, dx) - odom.yaw);
  const double distance = std::max(std::hypot(dx, dy), 1e-3);
  command.steering_angle = std::clamp(std::atan(2.0 * p.wheelbase * std::sin(alpha) / distance),
                                      -p.max_steering, p.max_steering);
  const double dt = state.last_stamp < 0.0 ? 0.0 : odom.stamp - state.last_stamp;
  state.last_stamp = odom.stamp;
  const double error = nearest->speed - v;
  state.speed_error_integral = std::clamp(state.speed_error_integral + error * dt, -5.0, 5.0);
  command.acceleration = std::clamp(
      nearest->acceleration + p.speed_gain * error + p.integral_gain * state.speed_error_integral,
      p.min_acceleration, p.max_acceleration);
  return command;
}

}  // namespace slipstream
