#include "raceline/lap_time_search.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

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
  // Solves and times one weight; false with the message set when the solve or evaluation failed.
  const auto try_weight = [&](double weight) {
    MinCurvatureOptions o = line_options;
    o.length_weight = weight;
    MinCurvatureResult line = OptimizeMinimumCurvature(track, o, warm);
    result.iterations += line.iterations;
    if (line.status != MinCurvatureStatus::kConverged &&
        line.status != MinCurvatureStatus::kMaxIterations) {
      result.message = fmt::format("length weight {}: {}", weight, line.message);
      return false;
    }
    LineEvaluation e = EvaluateLine(track, line.points, profile, evaluation);
    if (e.status != LineEvaluationStatus::kOk) {
      result.message = fmt::format("length weight {}: {}", weight, e.message);
      return false;
    }
    result.weights.push_back(weight);
    result.lap_times.push_back(e.lap_time);
    warm = line.offset;
    if (e.lap_time < best_time) {
      best_time = e.lap_time;
      result.line = std::move(line);
      result.evaluation = std::move(e);
      result.length_weight = weight;
    }
    return true;
  };

  for (const double w : options.length_weights) {
    if (!try_weight(w)) return result;
  }
  // Golden section on the bracket around the best grid weight.
  const auto& grid = options.length_weights;
  const auto best = static_cast<std::size_t>(
      std::find(grid.begin(), grid.end(), result.length_weight) - grid.begin());
  double a = grid[best > 0 ? best - 1 : 0];
  double b = grid[std::min(best + 1, grid.size() - 1)];
  constexpr double kInverseGolden = 0.6180339887498949;
  double lap_c = INFINITY, lap_d = INFINITY;
  double c = b - kInverseGolden * (b - a), d = a + kInverseGolden * (b - a);
  for (int k = 0; k < options.refinements && b > a; ++k) {
    if (!std::isfinite(lap_c)) {
      if (!try_weight(c)) return result;
      lap_c = result.lap_times.back();
    }
    if (!std::isfinite(lap_d)) {
      if (!try_weight(d)) return result;
      lap_d = result.lap_times.back();
    }
    if (lap_c < lap_d) {
      b = d;
      d = c;
      lap_d = lap_c;
      c = b - kInverseGolden * (b - a);
      lap_c = INFINITY;
    } else {
      a = c;
      c = d;
      lap_c = lap_d;
      d = a + kInverseGolden * (b - a);
      lap_d = INFINITY;
    }
  }
  result.ok = true;
  result.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace slipstream
