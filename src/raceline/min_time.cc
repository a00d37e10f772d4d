#include "raceline/min_time.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "raceline/shifted_line.h"

namespace slipstream {

std::string Validate(const MinTimeOptions& o) {
  if (o.max_iterations < 1) return "max_iterations: must be at least 1";
  if (!std::isfinite(o.tolerance) || o.tolerance <= 0.0) {
    return "tolerance: must be a positive number of seconds";
  }
  if (!std::isfinite(o.length_metric) || o.length_metric < 0.0) {
    return "length_metric: must be >= 0";
  }
  if (!std::isfinite(o.ridge) || o.ridge <= 0.0) return "ridge: must be a positive number";
  if (o.max_steps_per_stage < 1) return "max_steps_per_stage: must be at least 1";
  if (!std::isfinite(o.corridor_penalty) || o.corridor_penalty < 0.0) {
    return "corridor_penalty: must be >= 0";
  }
  if (!std::isfinite(o.evaluation_spacing) || o.evaluation_spacing <= 0.0) {
    return "evaluation_spacing: must be a positive number of metres";
  }
  if (!std::isfinite(o.smoothing) || o.smoothing <= 0.0) {
    return "smoothing: must be a positive fraction of the top speed squared";
  }
  if (o.smoothing_stages < 1) return "smoothing_stages: must be at least 1";
  return {};
}

namespace {

std::span<const double> Span(const Eigen::VectorXd& v) {
  return {v.data(), static_cast<std::size_t>(v.size())};
}

// One evaluation of the objective: the lap time of the speed profile on the line splined from the
// shifts (GridLapModel), with the corridor penalty, and when asked for their gradient.
struct GridLap {
  bool ok = false;
  std::string message;
  double lap_time = 0.0;     // s, of the speed profile
  double objective = 0.0;    // the lap time plus the corridor penalty
  double max_excess = 0.0;   // m, the fine line's largest excursion past its corridor
  Eigen::VectorXd gradient;  // ∂objective/∂α, s/m, when asked for
  // Per reference point, the lap time's sensitivity to curvature there, |∂T/∂κ| summed over the
  // fine points within half a step of it, s·m: where the step metric makes curvature costly.
  std::vector<double> curvature_sensitivity;
};

// Shifts on the reference grid (n points, uniform spacing h) to shifts `m` times finer, by the
// periodic cubic spline through the grid's values: the line the lap time is computed on is then
// smooth between the reference points, as the spline `laptime` draws through them is. On the
// points alone the discrete profile rewards lines that put their curvature into single points
// where the car is below its limit (found in practice: a lap 0.8 s faster on the grid was 2 s
// slower splined). The map is linear, so its transpose carries the fine gradient back.
class SplineUpsampler {
 public:
  SplineUpsampler(std::size_t n, std::size_t m, double h) : n_(n), m_(m), h_(h) {
    if (m_ == 1) return;
    // Second derivatives M of the spline: (M_{k−1} + 4 M_k + M_{k+1}) / 6 = (Δ²α)_k / h².
    std::vector<Eigen::Triplet<double>> triplets;
    for (std::size_t k = 0; k < n; ++k) {
      const auto r = static_cast<int>(k);
      triplets.emplace_back(r, r, 4.0 / 6.0);
      triplets.emplace_back(r, static_cast<int>((k + 1) % n), 1.0 / 6.0);
      triplets.emplace_back(r, static_cast<int>((k + n - 1) % n), 1.0 / 6.0);
    }
    Eigen::SparseMatrix<double> a(static_cast<int>(n), static_cast<int>(n));
    a.setFromTriplets(triplets.begin(), triplets.end());
    ldlt_.compute(a);
  }

  std::size_t fine_size() const { return n_ * m_; }

  Eigen::VectorXd Up(const Eigen::VectorXd& alpha) const {
    if (m_ == 1) return alpha;
    const Eigen::VectorXd second = ldlt_.solve(SecondDifference(alpha));
    Eigen::VectorXd fine(static_cast<Eigen::Index>(n_ * m_));
    for (std::size_t k = 0; k < n_; ++k) {
      const std::size_t k1 = (k + 1) % n_;
      for (std::size_t j = 0; j < m_; ++j) {
        const Weights w = WeightsAt(j);
        fine[static_cast<Eigen::Index>(k * m_ + j)] = w.value0 * alpha[k] + w.value1 * alpha[k1] +
                                                      w.second0 * second[k] +
                                                      w.second1 * second[k1];
      }
    }
    return fine;
  }

  Eigen::VectorXd Down(const Eigen::VectorXd& fine_gradient) const {
    if (m_ == 1) return fine_gradient;
    Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n_));
    Eigen::VectorXd g_second = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n_));
    for (std::size_t k = 0; k < n_; ++k) {
      const std::size_t k1 = (k + 1) % n_;
      for (std::size_t j = 0; j < m_; ++j) {
        const Weights w = WeightsAt(j);
        const double f = fine_gradient[static_cast<Eigen::Index>(k * m_ + j)];
        g[k] += w.value0 * f;
        g[k1] += w.value1 * f;
        g_second[k] += w.second0 * f;
        g_second[k1] += w.second1 * f;
      }
    }
    // Both the cyclic (1, 4, 1) / 6 matrix and the second difference are symmetric.
    return g + SecondDifference(ldlt_.solve(g_second));
  }

 private:
  struct Weights {
    double value0, value1, second0, second1;
  };
  Weights WeightsAt(std::size_t j) const {
    const double t = static_cast<double>(j) / static_cast<double>(m_), u = 1.0 - t;
    const double c = h_ * h_ / 6.0;
    return {u, t, c * (u * u * u - u), c * (t * t * t - t)};
  }
  Eigen::VectorXd SecondDifference(const Eigen::VectorXd& x) const {
    Eigen::VectorXd out(static_cast<Eigen::Index>(n_));
    for (std::size_t k = 0; k < n_; ++k) {
      out[k] = (x[(k + n_ - 1) % n_] - 2.0 * x[k] + x[(k + 1) % n_]) / (h_ * h_);
    }
    return out;
  }

  std::size_t n_, m_;
  double h_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
};

// The lap time of the line through shifts on the reference grid, splined `subdivisions` times
// finer (SplineUpsampler), and its gradient by the grid's shifts.
class GridLapModel {
 public:
  GridLapModel(const Track& track, const ShiftReference& coarse, std::size_t subdivisions,
               const SpeedProfileParams& params, LapStart start, double keep_out = 0.0,
               double corridor_penalty = 0.0)
      : track_(track),
        penalty_(corridor_penalty),
        params_(params),
        start_(start),
        upsampler_(coarse.s.size(), subdivisions,
                   track.Length() / static_cast<double>(coarse.s.size())) {
    std::vector<double> s(upsampler_.fine_size());
    const double h = track.Length() / static_cast<double>(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = coarse.s[0] + h * static_cast<double>(i);
    ref_ = MakeShiftReference(track, s);
    line_.resize(s.size());
    lower_.resize(s.size());
    upper_.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      line_[i].banking = track.Banking(ref_.s[i]);
      lower_[i] = -(track.LaneWidthRight(ref_.s[i]) - keep_out);
      upper_[i] = track.LaneWidthLeft(ref_.s[i]) - keep_out;
    }
  }

  // The exact lap time (smoothing 0, no gradient) or the surrogate of ComputeLapTimeGradient
  // with its gradient.
  GridLap Evaluate(const Eigen::VectorXd& coarse_alpha, bool with_gradient,
                   double smoothing = 0.0) {
    const Eigen::VectorXd alpha = upsampler_.Up(coarse_alpha);
    const std::size_t n = ref_.s.size();
    const std::span<const double> a = Span(alpha);
    points_ = ShiftedPoints(ref_, a);
    height_.resize(n);
    for (std::size_t i = 0; i < n; ++i) height_[i] = track_.SurfaceHeight(ref_.s[i], a[i]);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      line_[i].ds = Norm(points_[j] - points_[i]);
      line_[i].curvature = CurvatureAt(ref_, a, i).value;
      line_[i].grade = line_[i].ds > 0.0 ? (height_[j] - height_[i]) / line_[i].ds : 0.0;
    }
    GridLap out;
    // The corridor holds at the reference points as bounds; between them the fine line is held
    // in it by a quadratic penalty on its excursions.
    double penalty = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double excess = std::max(a[i] - upper_[i], lower_[i] - a[i]);
      if (excess > 0.0) {
        penalty += penalty_ * excess * excess;
        out.max_excess = std::max(out.max_excess, excess);
      }
    }
    if (!with_gradient) {
      const SpeedProfile profile = ComputeSpeedProfile(line_, params_, start_);
      out.ok = profile.status == SpeedProfileStatus::kOk;
      out.message = profile.message;
      out.lap_time = profile.lap_time;
      out.objective = out.lap_time + penalty;
      return out;
    }
    const LapTimeGradient g =
        ComputeLapTimeGradient(line_, params_, start_, smoothing, &workspace_);
    out.ok = g.profile.status == SpeedProfileStatus::kOk;
    out.message = g.profile.message;
    out.lap_time = g.profile.lap_time;
    out.objective = out.lap_time + penalty;
    if (!out.ok) return out;
    // Chain rule from (ds, κ, grade) per point to the shifts: κ_i moves with α_{i−1}, α_i,
    // α_{i+1}; ds_i with α_i, α_{i+1}; grade_i = (h_{i+1} − h_i) / ds_i with both heights
    // (h_i = the road's height at (s_i, α_i)) and with ds_i.
    out.gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    Eigen::VectorXd& grad = out.gradient;
    constexpr double kSlopeStep = 0.05;  // m, for the road's cross slope dh/dα
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t ip = (i + n - 1) % n, in = (i + 1) % n;
      const ShiftedCurvature k = CurvatureAt(ref_, a, i);
      grad[ip] += g.d_curvature[i] * k.d_prev;
      grad[i] += g.d_curvature[i] * k.d_this;
      grad[in] += g.d_curvature[i] * k.d_next;
      const double ds = line_[i].ds;
      const Vec2 chord = points_[in] - points_[i];
      const double d_ds = g.d_ds[i] - g.d_grade[i] * line_[i].grade / ds;
      grad[i] -= d_ds * Dot(chord, ref_.normal[i]) / ds;
      grad[in] += d_ds * Dot(chord, ref_.normal[in]) / ds;
      const double d_height = g.d_grade[i] / ds;  // ∂T/∂h_{i+1}; −that for h_i
      const auto slope = [&](std::size_t m) {
        return (track_.SurfaceHeight(ref_.s[m], a[m] + kSlopeStep) -
                track_.SurfaceHeight(ref_.s[m], a[m] - kSlopeStep)) /
               (2.0 * kSlopeStep);
      };
      if (d_height != 0.0) {
        grad[in] += d_height * slope(in);
        grad[i] -= d_height * slope(i);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (a[i] > upper_[i]) grad[i] += 2.0 * penalty_ * (a[i] - upper_[i]);
      if (a[i] < lower_[i]) grad[i] -= 2.0 * penalty_ * (lower_[i] - a[i]);
    }
    out.gradient = upsampler_.Down(grad);
    const std::size_t m = n / static_cast<std::size_t>(coarse_alpha.size());
    out.curvature_sensitivity.assign(static_cast<std::size_t>(coarse_alpha.size()), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      out.curvature_sensitivity[((i + m / 2) / m) % out.curvature_sensitivity.size()] +=
          std::abs(g.d_curvature[i]);
    }
    return out;
  }

 private:
  const Track& track_;
  double penalty_;
  std::vector<double> lower_, upper_;  // the fine line's corridor
  const SpeedProfileParams& params_;
  LapStart start_;
  SplineUpsampler upsampler_;
  ShiftReference ref_;  // the fine grid
  LapTimeGradientWorkspace workspace_;
  std::vector<LinePoint> line_;
  std::vector<Vec2> points_;
  std::vector<double> height_;
};

// The step metric Jᵀ W J / mean + w L / 2 + ε I at the shifts α (L's diagonal is 2), W_i the
// lap time's sensitivity to the curvature at point i over that curvature (floored at 1e-3 1/m):
// a Gauss–Newton-like curvature cost, units of ∂²T/∂κ², heavy at the points that limit a speed
// (a corner at its lateral limit) and light where the car is not at the grip limit.
Eigen::SparseMatrix<double> StepMetric(const ShiftReference& ref, const Eigen::VectorXd& alpha,
                                       const std::vector<double>& sensitivity,
                                       const MinTimeOptions& options) {
  const std::size_t n = ref.s.size();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const ShiftedCurvature k = CurvatureAt(ref, Span(alpha), i);
    const auto row = static_cast<int>(i);
    const double w = std::sqrt(sensitivity[i] / std::max(std::abs(k.value), 1e-3) + 1e-12);
    triplets.emplace_back(row, static_cast<int>((i + n - 1) % n), w * k.d_prev);
    triplets.emplace_back(row, row, w * k.d_this);
    triplets.emplace_back(row, static_cast<int>((i + 1) % n), w * k.d_next);
  }
  Eigen::SparseMatrix<double> jacobian(static_cast<int>(n), static_cast<int>(n));
  jacobian.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SparseMatrix<double> metric = Eigen::SparseMatrix<double>(jacobian.transpose()) * jacobian;
  metric /= metric.diagonal().mean();
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = static_cast<int>(i), next = static_cast<int>((i + 1) % n);
    const double coupling =
        0.5 * options.length_metric * Dot(ref.normal[i], ref.normal[(i + 1) % n]);
    metric.coeffRef(r, r) += options.length_metric + options.ridge;
    metric.coeffRef(r, next) -= coupling;
    metric.coeffRef(next, r) -= coupling;
  }
  return metric;
}

}  // namespace

GridLapTime ComputeGridLapTime(const Track& track, const ShiftReference& reference,
                               std::span<const double> offset, const SpeedProfileParams& params,
                               LapStart start, bool with_gradient, std::size_t subdivisions,
                               double smoothing) {
  GridLapTime out;
  if (offset.size() != reference.s.size() || offset.size() < 3 || subdivisions < 1) {
    out.message = fmt::format("{} offsets for {} reference points (at least 3), {} subdivisions",
                              offset.size(), reference.s.size(), subdivisions);
    return out;
  }
  GridLapModel model(track, reference, subdivisions, params, start);
  const GridLap lap = model.Evaluate(
      Eigen::Map<const Eigen::VectorXd>(offset.data(), static_cast<Eigen::Index>(offset.size())),
      with_gradient || smoothing > 0.0, smoothing);
  out.ok = lap.ok;
  out.message = lap.message;
  out.lap_time = lap.lap_time;
  out.gradient.assign(lap.gradient.data(), lap.gradient.data() + lap.gradient.size());
  return out;
}

MinTimeResult OptimizeMinimumTime(const Track& track, const MinCurvatureOptions& corridor,
                                  const MinCurvatureResult& start, const SpeedProfileParams& params,
                                  const MinTimeOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  MinTimeResult result;
  for (const std::string& error : {Validate(options), Validate(corridor), Validate(params)}) {
    if (!error.empty()) {
      result.message = error;
      return result;
    }
  }
  const std::size_t n = start.s_reference.size();
  if (n < 8 || start.offset.size() != n || start.lower.size() != n || start.upper.size() != n) {
    result.message = fmt::format(
        "the start line needs at least 8 reference points with an offset and bounds each, got {} "
        "points, {} offsets, {} and {} bounds",
        n, start.offset.size(), start.lower.size(), start.upper.size());
    return result;
  }
  const ShiftReference ref = MakeShiftReference(track, start.s_reference);
  result.lower = start.lower;
  result.upper = start.upper;
  Eigen::VectorXd alpha =
      Eigen::Map<const Eigen::VectorXd>(start.offset.data(), static_cast<Eigen::Index>(n));
  const auto subdivisions = static_cast<std::size_t>(
      std::max(1.0, std::round(corridor.step / options.evaluation_spacing)));
  const double keep_out = 0.5 * corridor.vehicle_width + corridor.safety_margin;
  GridLapModel model(track, ref, subdivisions, params, options.start, keep_out,
                     options.corridor_penalty);
  BoxQpSolver solver(options.qp);
  BoxQpProblem qp;
  qp.lower = Eigen::Map<const Eigen::VectorXd>(result.lower.data(), static_cast<Eigen::Index>(n));
  qp.upper = Eigen::Map<const Eigen::VectorXd>(result.upper.data(), static_cast<Eigen::Index>(n));
  alpha = alpha.cwiseMax(qp.lower).cwiseMin(qp.upper);
  const GridLap first = model.Evaluate(alpha, false);
  if (!first.ok) {
    result.message = "the start line's speed profile: " + first.message;
    return result;
  }
  result.initial_grid_lap_time = first.lap_time;
  Eigen::VectorXd best = alpha;
  GridLap best_lap = first;
  const double top = params.max_speed * params.max_speed;
  bool converged = false;
  double scale = 0.0;  // the trust region's ρ: the step's metric is ρ M
  // Continuation: the surrogate's smoothing shrinks stage by stage towards the exact profile;
  // after each stage the exact objective decides whether its line is the best so far.
  for (int stage = 0; stage < options.smoothing_stages; ++stage) {
    const double smoothing = options.smoothing * top * std::pow(0.25, stage) / corridor.step;
    GridLap lap = model.Evaluate(alpha, true, smoothing);
    if (!lap.ok) break;
    Eigen::SparseMatrix<double> metric = StepMetric(ref, alpha, lap.curvature_sensitivity, options);
    if (scale == 0.0) scale = lap.gradient.norm();
    converged = false;
    int steps = 0;
    while (steps < options.max_steps_per_stage && result.iterations < options.max_iterations) {
      // min gᵀΔ + ½ ρ ΔᵀMΔ over the box, in α' = α + Δ and divided by ρ.
      qp.hessian = metric;
      qp.linear = lap.gradient / scale - metric * alpha;
      Eigen::VectorXd next = alpha;
      const BoxQpSummary summary = solver.Solve(qp, next);
      ++result.iterations;
      ++steps;
      result.qp_iterations += summary.iterations;
      if (summary.status != BoxQpStatus::kConverged) {
        result.status = MinTimeStatus::kSolverFailed;
        result.message = fmt::format("QP of step {}: {}", result.iterations, summary.message);
        return result;
      }
      const Eigen::VectorXd step = next - alpha;
      const double predicted = -(lap.gradient.dot(step) + 0.5 * scale * step.dot(metric * step));
      if (predicted < options.tolerance) {
        converged = true;
        break;
      }
      const GridLap trial = model.Evaluate(next, true, smoothing);
      const double ratio = trial.ok ? (lap.objective - trial.objective) / predicted : -1.0;
      if (ratio > 0.1) {
        alpha = next;
        lap = trial;
        metric = StepMetric(ref, alpha, lap.curvature_sensitivity, options);
        ++result.accepted;
        if (ratio > 0.75) scale *= 0.5;
        if (ratio < 0.25) scale *= 2.0;
      } else {
        scale *= 4.0;
      }
    }
    const GridLap exact = model.Evaluate(alpha, false);
    if (exact.ok && exact.objective < best_lap.objective) {
      best_lap = exact;
      best = alpha;
    }
  }
  alpha = best;
  result.grid_lap_time = best_lap.lap_time;
  result.max_corridor_excess = best_lap.max_excess;
  result.status = converged ? MinTimeStatus::kConverged : MinTimeStatus::kMaxIterations;
  if (!converged) {
    result.message = fmt::format("still improving after {} steps", result.iterations);
  }
  result.s_reference = start.s_reference;
  result.offset.assign(alpha.data(), alpha.data() + n);
  result.points = ShiftedPoints(ref, result.offset);
  result.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

MinTimeChoice OptimizeMinimumTimeFromBlend(const Track& track, const MinCurvatureOptions& corridor,
                                           const MinCurvatureResult& blend,
                                           const LineEvaluation& blend_evaluation,
                                           const SpeedProfileParams& params,
                                           const MinTimeOptions& options,
                                           const LineEvaluationOptions& evaluation) {
  MinTimeChoice choice;
  choice.optimized = OptimizeMinimumTime(track, corridor, blend, params, options);
  if (choice.optimized.status == MinTimeStatus::kInvalidInput ||
      choice.optimized.status == MinTimeStatus::kSolverFailed) {
    choice.kept_reason =
        "blend (the min-time optimization failed: " + choice.optimized.message + ")";
    return choice;
  }
  choice.evaluation = EvaluateLine(track, choice.optimized.points, params, evaluation);
  if (choice.evaluation.status != LineEvaluationStatus::kOk) {
    choice.kept_reason = "blend (the min-time line: " + choice.evaluation.message + ")";
  } else if (choice.evaluation.lap_time > blend_evaluation.lap_time) {
    choice.kept_reason =
        fmt::format("blend (the min-time line is slower: {:.3f} s)", choice.evaluation.lap_time);
  } else {
    choice.kept = true;
    choice.kept_reason = "min-time";
  }
  return choice;
}

}  // namespace slipstream
