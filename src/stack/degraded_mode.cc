#include "stack/degraded_mode.h"

#include <algorithm>
#include <cmath>

namespace slipstream {
namespace {

bool InRange(double v, double low, double high) { return v >= low && v <= high; }

}  // namespace

std::string Validate(const DegradedModeParams& p) {
  if (!InRange(p.odometry_timeout, 0.0, 10.0)) return "odometry_timeout: must be in [0, 10] s";
  if (!InRange(p.odometry_gate, 0.1, 1000.0)) return "odometry_gate: must be in [0.1, 1000] m";
  if (!InRange(p.odometry_gate_growth, 0.0, 1000.0)) {
    return "odometry_gate_growth: must be in [0, 1000] m/s";
  }
  if (!InRange(p.max_outlier_time, 0.0, 60.0)) return "max_outlier_time: must be in [0, 60] s";
  if (!InRange(p.dead_reckoning_brake_after, 0.0, 60.0)) {
    return "dead_reckoning_brake_after: must be in [0, 60] s";
  }
  if (!InRange(p.dead_reckoning_accel, -20.0, 20.0)) {
    return "dead_reckoning_accel: must be in [-20, 20] m/s²";
  }
  if (!InRange(p.max_scan_age, 0.0, 10.0)) return "max_scan_age: must be in [0, 10] s";
  if (!InRange(p.perception_timeout, 0.0, 1e6)) return "perception_timeout: must be >= 0 s";
  if (!(p.odometry_filter_gain > 0.0 && p.odometry_filter_gain <= 1.0)) {
    return "odometry_filter_gain: must be in (0, 1]";
  }
  if (!InRange(p.nonfinite_brake, -20.0, 0.0)) return "nonfinite_brake: must be in [-20, 0] m/s²";
  return {};
}

msgs::Odometry DeadReckon(const msgs::Odometry& odometry, double acceleration, double stamp) {
  msgs::Odometry o = odometry;
  const double span = stamp - odometry.stamp;
  if (!(span > 0.0) || !std::isfinite(span)) return o;
  // At most 10⁴ steps (100 s at 10 ms; longer spans take longer steps): a stamp from far in the
  // future must not hang the stack.
  const int steps = static_cast<int>(std::min(std::ceil(span / 0.01), 1e4));
  const double dt = span / steps;
  for (int i = 0; i < steps; ++i) {
    // Midpoint in yaw and speed: the base-frame velocity rotated into the map frame.
    const double yaw_mid = o.yaw + 0.5 * o.angular_z * dt;
    const double vx_mid = std::max(0.0, o.linear_x + 0.5 * acceleration * dt);
    o.x += (vx_mid * std::cos(yaw_mid) - o.linear_y * std::sin(yaw_mid)) * dt;
    o.y += (vx_mid * std::sin(yaw_mid) + o.linear_y * std::cos(yaw_mid)) * dt;
    o.yaw += o.angular_z * dt;
    o.linear_x = std::max(0.0, o.linear_x + acceleration * dt);
  }
  o.stamp = stamp;
  return o;
}

bool IsFinite(const msgs::Odometry& o) {
  return std::isfinite(o.stamp) && std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.z) &&
         std::isfinite(o.yaw) && std::isfinite(o.linear_x) && std::isfinite(o.linear_y) &&
         std::isfinite(o.angular_z);
}

}  // namespace slipstream
