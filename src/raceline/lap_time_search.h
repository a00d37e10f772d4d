#pragma once

#include <string>
#include <vector>

#include "raceline/line_evaluation.h"
#include "raceline/min_curvature.h"
#include "raceline/speed_profile.h"
#include "track/track.h"

namespace slipstream {

struct LapTimeSearchOptions {
  /// Length weights tried first (MinCurvatureOptions::length_weight), in increasing order.
  std::vector<double> length_weights = {0.0, 0.5, 1.0, 2.0, 4.0};
  /// Golden-section steps between the neighbours of the best weight of the grid.
  int refinements = 4;
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const LapTimeSearchOptions& options);

/// A blend the search tried and left out: its solve failed, or its line, splined through the
/// optimized points, leaves the track between them (a corridor of a few centimetres on a 5 m step).
struct SkippedBlend {
  double length_weight = 0.0;
  std::string message;  ///< why, e.g. "the line leaves the track 0.20 m beyond the left limit ..."
};

struct LapTimeSearchResult {
  bool ok = false;
  std::string message;
  MinCurvatureResult line;      ///< the fastest line found
  LineEvaluation evaluation;    ///< its speed profile and lap time
  double length_weight = 0.0;   ///< its weight
  std::vector<double> weights;  ///< every weight tried, in order
  std::vector<double> lap_times;
  std::vector<SkippedBlend> skipped;  ///< blends that failed, in the order tried
  int iterations = 0;                 ///< linearizations over all solves
  double solve_time = 0.0;            ///< s, all solves and evaluations
};

/// The fastest of the minimum-curvature / shortest-path blends (Braghin et al. 2008): minimum
/// curvature alone is not minimum time — where a car is power-limited rather than grip-limited a
/// shorter line wins — so the length weight is searched for the lowest lap time of the speed
/// profile. Each solve starts from the previous one's offsets. The lap time is not guaranteed
/// unimodal in the weight: this returns the best line it tried, with the whole list. A blend that
/// fails (solver, or a line off the track) is skipped and the search goes on; it fails only when
/// the corridor itself is infeasible (too narrow for the car, bad options) or no blend succeeds.
LapTimeSearchResult SearchLapTimeBlend(const Track& track, const MinCurvatureOptions& line_options,
                                       const SpeedProfileParams& profile,
                                       const LapTimeSearchOptions& options = {},
                                       const LineEvaluationOptions& evaluation = {});

}  // namespace slipstream
