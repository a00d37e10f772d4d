#include "planning/lane_path.h"

#include <fmt/format.h>

#include <cmath>

#include "common/input_error.h"
#include "raceline/line_evaluation.h"

namespace slipstream {

LanePath MakeLanePath(const Track& track, std::string name, std::span<const Vec2> points,
                      const SpeedProfileParams& profile, const LanePathOptions& options) {
  const SpeedProfileParams scaled = ScaleGrip(profile, options.grip_scale);
  const LineEvaluation line = EvaluateLine(track, points, scaled);
  if (line.status != LineEvaluationStatus::kOk) {
    throw InputError(fmt::format("lane '{}': {}", name, line.message));
  }
  LanePath path;
  path.name = std::move(name);
  path.spacing = line.s.size() > 1 ? line.s[1] - line.s[0] : 1.0;
  path.lap_time = line.lap_time;
  path.track_s = line.track_s;
  path.track_d = line.track_d;
  path.points.resize(line.s.size());
  for (std::size_t i = 0; i < line.s.size(); ++i) {
    msgs::TrajectoryPoint& q = path.points[i];
    q.x = line.position[i].x;
    q.y = line.position[i].y;
    q.yaw = line.heading[i];
    q.curvature = line.curvature[i];
    q.banking = line.banking[i];
    q.speed = options.speed_scale * line.speed[i];
    q.acceleration = options.speed_scale * options.speed_scale * line.acceleration[i];
  }
  return path;
}

std::size_t NearestPathIndex(const LanePath& path, const Vec2& p, long hint) {
  const auto n = static_cast<long>(path.points.size());
  const auto distance2 = [&](long i) {
    const msgs::TrajectoryPoint& q = path.points[static_cast<std::size_t>(((i % n) + n) % n)];
    return (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y);
  };
  long best = 0;
  if (hint < 0) {
    for (long i = 1; i < n; ++i) {
      if (distance2(i) < distance2(best)) best = i;
    }
    return static_cast<std::size_t>(best);
  }
  // Walk downhill from the hint (a car moves a few metres between calls).
  best = hint;
  for (int step = 0; step < 2 * n; ++step) {
    if (distance2(best + 1) < distance2(best)) {
      ++best;
    } else if (distance2(best - 1) < distance2(best)) {
      --best;
    } else {
      break;
    }
  }
  return static_cast<std::size_t>(((best % n) + n) % n);
}

}  // namespace slipstream
