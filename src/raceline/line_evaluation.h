#pragma once

#include <span>
#include <string>
#include <vector>

#include "geometry/vec2.h"
#include "raceline/speed_profile.h"
#include "track/track.h"

namespace slipstream {

struct LineEvaluationOptions {
  /// Spacing of the evaluation points along the line, m: every line is re-splined at this spacing
  /// so that lines given at different resolutions are compared on equal terms.
  double spacing = 1.0;
  /// How far past a track limit a point may lie and still count as on the track, m: the limits
  /// are linear between the track's knots, and a line drawn on the boundary (TUM's racelines touch
  /// it) lands a few millimetres either side.
  double edge_tolerance = 0.02;
  /// A flying lap, or one from rest at the line's first point (ComputeSpeedProfile).
  LapStart start = LapStart::kFlying;
};

enum class LineEvaluationStatus { kOk, kInvalidLine, kLeavesTrack, kInfeasible };

/// A closed line with its speed profile: what `slipstream laptime` reports and what a raceline
/// file holds, point by point at the evaluation spacing.
struct LineEvaluation {
  LineEvaluationStatus status = LineEvaluationStatus::kInvalidLine;
  std::string message;
  std::vector<double> s;             ///< m along the line, from its first point
  std::vector<Vec2> position;        ///< map frame
  std::vector<double> heading;       ///< ENU yaw, rad
  std::vector<double> curvature;     ///< 1/m
  std::vector<double> banking;       ///< rad, the road's under each point (LinePoint's sign)
  std::vector<double> speed;         ///< m/s
  std::vector<double> acceleration;  ///< m/s²
  std::vector<double> track_s;       ///< m, the centerline arc length beside each point
  std::vector<double> track_d;       ///< m, lateral offset from the centerline (left > 0)
  double lap_time = 0.0;
  double finish_speed = 0.0;  ///< m/s over the line at the end of the lap
  LapStart start = LapStart::kFlying;
  double length = 0.0;
  double max_abs_curvature = 0.0;
  /// Least distance from a point of the line to a track limit, m (< 0 once outside).
  double min_edge_distance = 0.0;
};

/// Splines the closed line through `points` (driving order, the first not repeated at the end),
/// samples it every `spacing` metres, checks that each sample lies within the track limits, reads
/// the banking and road height under it and runs the speed profile. Needs ≥ 3 distinct points.
LineEvaluation EvaluateLine(const Track& track, std::span<const Vec2> points,
                            const SpeedProfileParams& params,
                            const LineEvaluationOptions& options = {});

}  // namespace slipstream
