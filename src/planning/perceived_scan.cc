#include "planning/perceived_scan.h"

#include <algorithm>
#include <cmath>

namespace slipstream {

void DescribeScan(const PerceptionPipeline& pipeline, const Pose2& ego, const Track& track,
                  const SampledFrenet& frenet, const LateralNudgeParams* obstacles_for,
                  PerceivedScan& out) {
  out.nearest_ahead.fill(INFINITY);
  out.obstacles.clear();
  const auto& points = pipeline.points_base();
  const auto& cropped = pipeline.cropped_indices();
  // With lanes.method tracks the gap keeping follows the tracked cars (PerceptionResult::
  // nearest_track_ahead), and the points' lanes are left unclassified.
  if (pipeline.params().lanes.method != LaneMethod::kTracks) {
    const auto& mask = pipeline.lane_mask();
    for (std::size_t i = 0; i < cropped.size(); ++i) {
      const Vec3& p = points[cropped[i]];
      if (p.x <= 0.0) continue;
      for (std::size_t lane = 0; lane < 3; ++lane) {
        if (mask[i] & (1u << lane))
          out.nearest_ahead[lane] = std::min(out.nearest_ahead[lane], p.x);
      }
    }
  }
  if (obstacles_for == nullptr) return;
  const LateralNudgeParams& nudge = *obstacles_for;
  const FrenetPoint ego_track = track.ToFrenet({ego.x, ego.y});
  out.ego = ego;
  out.ego_s = ego_track.s;
  const double c = std::cos(ego.yaw), sn = std::sin(ego.yaw);
  out.obstacles.reserve(cropped.size());
  for (const std::uint32_t i : cropped) {
    const Vec3& p = points[i];
    // Far outside the window the nudge and the gap keeping look at (a few metres of slack for the
    // difference between the heading and the track).
    if (p.x < -nudge.range_behind - 5.0 || p.x > nudge.range_ahead + 5.0) continue;
    const Vec2 p_map{ego.x + c * p.x - sn * p.y, ego.y + sn * p.x + c * p.y};
    const std::optional<FrenetPoint> q = frenet.Project(p_map, ego_track.s + p.x);
    // Off the track, or at its limits, is the wall, not a car (the NPCs stay on the track).
    if (!q || q->d > track.WidthLeft(q->s) - nudge.edge_band ||
        q->d < nudge.edge_band - track.WidthRight(q->s)) {
      continue;
    }
    out.obstacles.push_back({p.x, *q});
  }
}

}  // namespace slipstream
