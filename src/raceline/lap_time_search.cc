#include "raceline/lap_time_search.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

namespace slipstream {

std::string Validate(const LapTimeSearchOptions& o) {
  if (o.length_weights.empty()) return "length_weights: needs at least one weight";
  for (std::size_t i = 0; i < o.length_weights.size(); ++i) {
    if (!std::isfinite(o.length_weights[i]) || o.length_weights[i] < 0.0) {
      return "length_weights: every weight must be >= 0";
    }
    if (i > 0 && o.length_weights[i] <= o.length_weights[i - 1]) {
      return "length_weights: must be increasing";
    }
  }
  if (o.refinements < 0) return "refinements: must be >= 0";
  return {};
}

LapTimeSearchResult SearchLapTimeBlend(const Track& track, const MinCurvatureOptions& line_options,
                                       const SpeedProfileParams& profile,
                                       const LapTimeSearchOptions& options,
                                       const LineEvaluationOptions& evaluation) {
  const auto t0 = std::chrono::steady_clock::now();
  LapTimeSearchResult result;
  if (std::string error = Validate(options); !error.empty()) {
    result.message = error;
    return result;
  }
  std::vector<double> warm;
  double best_time = INFINITY;
  // Solves and times one weight: its lap time, INFINITY when the blend was skipped (a failed solve
  // or a line that leaves the track), nullopt when the corridor itself is infeasible (every weight
  // would fail the same way; result.message says why).
  const auto try_weight = [&](double weight) -> std::optional<double> {
    MinCurvatureOptions o = line_options;
    o.length_weight = weight;
    MinCurvatureResult line = OptimizeMinimumCurvature(track, o, warm);
    result.iterations += line.iterations;
    if (line.status == MinCurvatureStatus::kTrackTooNarrow ||
        line.status == MinCurvatureStatus::kInvalidOptions) {
      result.message = line.message;
      return std::nullopt;
    }
    if (line.status == MinCurvatureStatus::kSolverFailed) {
      result.skipped.push_back({weight, line.message});
      return INFINITY;
    }
    LineEvaluation e = EvaluateLine(track, line.points, profile, evaluation);
    if (e.status != LineEvaluationStatus::kOk) {
      result.skipped.push_back({weight, e.message});
      return INFINITY;
    }
    result.weights.push_back(weight);
    result.lap_times.push_back(e.lap_time);
    warm = line.offset;
    const double lap_time = e.lap_time;
    if (lap_time < best_time) {
      best_time = lap_time;
      result.line = std::move(line);
      result.evaluation = std::move(e);
      result.length_weight = weight;
    }
    return lap_time;
  };

  const auto& grid = options.length_weights;
  std::vector<double> grid_times;
  for (const double w : grid) {
    const std::optional<double> lap = try_weight(w);
    if (!lap) return result;
    grid_times.push_back(*lap);
  }
  if (!std::isfinite(best_time)) {
    const SkippedBlend& first = result.skipped.front();
    result.message = fmt::format("every length weight failed; weight {}: {}", first.length_weight,
                                 first.message);
    return result;
  }
  // Golden section on the bracket around the best grid weight; a skipped blend counts as slower
  // than any line, so the bracket moves away from it.
  const auto best = static_cast<std::size_t>(
      std::min_element(grid_times.begin(), grid_times.end()) - grid_times.begin());
  double a = grid[best > 0 ? best - 1 : 0];
  double b = grid[std::min(best + 1, grid.size() - 1)];
  constexpr double kInverseGolden = 0.6180339887498949;
  std::optional<double> lap_c, lap_d;
  double c = b - kInverseGolden * (b - a), d = a + kInverseGolden * (b - a);
  for (int k = 0; k < options.refinements && b > a; ++k) {
    if (!lap_c) {
      lap_c = try_weight(c);
      if (!lap_c) return result;
    }
    if (!lap_d) {
      lap_d = try_weight(d);
      if (!lap_d) return result;
    }
    if (*lap_c < *lap_d) {
      b = d;
      d = c;
      lap_d = lap_c;
      c = b - kInverseGolden * (b - a);
      lap_c.reset();
    } else {
      a = c;
      c = d;
      lap_c = lap_d;
      d = a + kInverseGolden * (b - a);
      lap_d.reset();
    }
  }
  result.ok = true;
  result.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace slipstream
