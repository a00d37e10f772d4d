#include "control/tracking_error.h"

#include <algorithm>
#include <cmath>

#include "geometry/angles.h"

namespace slipstream {

TrackingError TrackingErrorOf(const msgs::Trajectory& trajectory, const Vec2& base) {
  const auto& pts = trajectory.points;
  if (pts.size() < 2)
    return {0.0, pts.empty() ? 0.0 : pts[0].speed, pts.empty() ? 0.0 : pts[0].yaw};
  const double x = base.x, y = base.y;
  double best = INFINITY;
  TrackingError out{0.0, pts[0].speed, pts[0].yaw};
  const std::size_t n = std::min<std::size_t>(pts.size() - 1, 20);
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = pts[i].x, ay = pts[i].y;
    const double dx = pts[i + 1].x - ax, dy = pts[i + 1].y - ay;
    const double len2 = dx * dx + dy * dy;
    if (len2 <= 0.0) continue;
    const double u = std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0);
    const double fx = ax + u * dx, fy = ay + u * dy;
    const double dist = std::hypot(x - fx, y - fy);
    if (dist < best) {
      best = dist;
      out.lateral = (dx * (y - ay) - dy * (x - ax)) / std::sqrt(len2);
      out.planned_speed = pts[i].speed + u * (pts[i + 1].speed - pts[i].speed);
      out.planned_yaw = WrapAngle(pts[i].yaw + u * WrapAngle(pts[i + 1].yaw - pts[i].yaw));
    }
  }
  return out;
}

}  // namespace slipstream
