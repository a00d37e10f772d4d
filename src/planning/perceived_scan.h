#pragma once

#include <array>
#include <vector>

#include "geometry/pose2.h"
#include "geometry/sampled_frenet.h"
#include "perception/pipeline.h"
#include "planning/lateral_nudge.h"
#include "track/track.h"

namespace slipstream {

/// A non-ground point in the crop box: its distance ahead in the base frame and its place on the
/// track, for the gap keeping and the nudge after the perception latency.
struct ObstaclePoint {
  double x_base = 0.0;
  FrenetPoint track;
};

/// One processed scan as the planner receives it, after the perception latency.
struct PerceivedScan {
  double stamp = 0.0;           ///< s, the scan's time
  double delivered = 0.0;       ///< s, when it reaches the planner
  double compute_time = 0.0;    ///< s, perception's wall time
  std::array<int, 3> counts{};  ///< points per lane (LaneId)
  /// m, per lane (LaneId): the nearest point ahead of base_link (x > 0) that counted for it;
  /// +inf when none.
  std::array<double, 3> nearest_ahead{};
  /// The ego when the scan was taken, and its track s (only filled with obstacles).
  Pose2 ego;
  double ego_s = 0.0;
  /// The crop box's points near the ego's window on the track and away from its limits (those
  /// are the wall): only when the nudge is on.
  std::vector<ObstaclePoint> obstacles;
  /// The tracked cars predicted over the planning horizon (the predictive strategy only).
  std::vector<PredictedObject> objects;
};

/// The planner's view of the pipeline's last scan, taken from `ego`: the nearest point ahead per
/// lane (left +inf with lanes.method tracks, whose gap keeping reads the tracks) and, with
/// `obstacles_for` (the nudge's parameters: its window and edge band), the obstacle points
/// projected onto the track from the scan's pose (the ego moves on during the latency; the track
/// does not). `out`'s buffers are reused.
void DescribeScan(const PerceptionPipeline& pipeline, const Pose2& ego, const Track& track,
                  const SampledFrenet& frenet, const LateralNudgeParams* obstacles_for,
                  PerceivedScan& out);

}  // namespace slipstream
