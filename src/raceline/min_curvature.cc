#include "raceline/min_curvature.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "raceline/shifted_line.h"

namespace slipstream {
namespace {

using Reference = ShiftReference;

std::span<const double> Span(const Eigen::VectorXd& v) {
  return {v.data(), static_cast<std::size_t>(v.size())};
}

double SumSquaredCurvature(const Reference& ref, const Eigen::VectorXd& alpha) {
  double sum = 0.0;
  for (std::size_t i = 0; i < ref.position.size(); ++i) {
    const double k = CurvatureAt(ref, Span(alpha), i).value;
    sum += k * k;
  }
  return sum;
}

double SumSquaredSegments(const Reference& ref, const Eigen::VectorXd& alpha) {
  const std::size_t n = ref.position.size();
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    sum += SquaredNorm(ref.position[j] + alpha[j] * ref.normal[j] - ref.position[i] -
                       alpha[i] * ref.normal[i]);
  }
  return sum;
}

}  // namespace

double SumSquaredCurvature(std::span<const Vec2> points) {
  const std::size_t n = points.size();
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 d1 = 0.5 * (points[(i + 1) % n] - points[(i + n - 1) % n]);
    const Vec2 d2 = points[(i + 1) % n] - 2.0 * points[i] + points[(i + n - 1) % n];
    const double speed = Norm(d1);
    const double k = Cross(d1, d2) / (speed * speed * speed);
    sum += k * k;
  }
  return sum;
}

std::string Validate(const MinCurvatureOptions& o) {
  if (!std::isfinite(o.step) || o.step <= 0.0) return "step: must be a positive number of metres";
  if (!std::isfinite(o.vehicle_width) || o.vehicle_width <= 0.0) {
    return "vehicle_width: must be a positive number of metres";
  }
  if (!std::isfinite(o.safety_margin) || o.safety_margin < 0.0) {
    return "safety_margin: must be >= 0 m";
  }
  if (o.min_iterations < 1) return "min_iterations: must be at least 1";
  if (o.max_iterations < o.min_iterations) return "max_iterations: must be >= min_iterations";
  if (!std::isfinite(o.curvature_error_tolerance) || o.curvature_error_tolerance <= 0.0) {
    return "curvature_error_tolerance: must be a positive number";
  }
  if (!std::isfinite(o.damping) || o.damping < 0.0) return "damping: must be >= 0";
  if (!std::isfinite(o.length_weight) || o.length_weight < 0.0) {
    return "length_weight: must be >= 0";
  }
  if (o.coarsening < 1) return "coarsening: must be at least 1";
  if (o.bound_refinements < 0) return "bound_refinements: must be >= 0";
  return {};
}

namespace {

// The reference points of one grid and the bounds on their shifts.
struct Grid {
  Reference ref;
  std::vector<double> s;
  Eigen::VectorXd lower, upper;
};

// Builds the grid of n points; an empty message means success.
std::string MakeGrid(const Track& track, std::size_t n, const MinCurvatureOptions& options,
                     Grid& grid) {
  const double length = track.Length();
  const double keep_out = 0.5 * options.vehicle_width + options.safety_margin;
  grid.s.resize(n);
  grid.lower.resize(n);
  grid.upper.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = length * static_cast<double>(i) / static_cast<double>(n);
    grid.s[i] = s;
    grid.lower[i] = -(track.LaneWidthRight(s) - keep_out);
    grid.upper[i] = track.LaneWidthLeft(s) - keep_out;
    if (grid.lower[i] > grid.upper[i]) {
      return fmt::format(
          "track '{}' at s = {:.1f} m is {:.2f} m wide, narrower than the car ({:.2f} m) plus "
          "twice the safety margin ({:.2f} m)",
          track.name(), s, track.LaneWidthLeft(s) + track.LaneWidthRight(s), options.vehicle_width,
          options.safety_margin);
    }
  }
  grid.ref = MakeShiftReference(track, grid.s);
  return {};
}

struct GaussNewtonSummary {
  bool converged = false;
  bool qp_failed = false;
  std::string message;
  int iterations = 0;
  int qp_iterations = 0;
  double curvature_error = 0.0;
};

// Sequential QP on one grid from the shifts in `alpha` (feasible), which hold the result.
GaussNewtonSummary GaussNewton(const Grid& grid, const MinCurvatureOptions& options,
                               int min_iterations, Eigen::VectorXd& alpha) {
  const Reference& ref = grid.ref;
  const std::size_t n = ref.position.size();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(3 * n);
  Eigen::SparseMatrix<double> jacobian(n, n);
  Eigen::VectorXd curvature(n);
  BoxQpSolver solver(options.qp);
  BoxQpProblem qp;
  qp.lower = grid.lower;
  qp.upper = grid.upper;
  // The length term's weight, ½ c Σ |Δp|² in the QP's ½-scaled objective.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const double c =
      options.length_weight * SumSquaredCurvature(ref, zero) / SumSquaredSegments(ref, zero);
  const auto true_objective = [&](const Eigen::VectorXd& a) {
    return SumSquaredCurvature(ref, a) + c * SumSquaredSegments(ref, a);
  };
  double objective = true_objective(alpha);
  GaussNewtonSummary out;
  while (out.iterations < options.max_iterations) {
    triplets.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const ShiftedCurvature k = CurvatureAt(ref, Span(alpha), i);
      curvature[i] = k.value;
      const auto row = static_cast<int>(i);
      triplets.emplace_back(row, static_cast<int>((i + n - 1) % n), k.d_prev);
      triplets.emplace_back(row, row, k.d_this);
      triplets.emplace_back(row, static_cast<int>((i + 1) % n), k.d_next);
    }
    jacobian.setFromTriplets(triplets.begin(), triplets.end());
    // ½ Σ (κ + J Δ)² with Δ = α' − α: H = JᵀJ (+ damping), f = Jᵀ(κ − J α); scaled to a unit mean
    // diagonal so that the QP's tolerances do not depend on the curvature's scale.
    Eigen::SparseMatrix<double> h = Eigen::SparseMatrix<double>(jacobian.transpose()) * jacobian;
    const double scale = h.diagonal().mean();
    const double damping = options.damping * scale;
    Eigen::VectorXd linear =
        jacobian.transpose() * (curvature - jacobian * alpha) - damping * alpha;
    for (std::size_t i = 0; i < n; ++i) {
      h.coeffRef(i, i) += damping;
      if (c > 0.0) {
        // ½ c Σ |p_{i+1} − p_i|² is exactly quadratic: d²/dα_i² = 2c,
        // d²/dα_i dα_{i+1} = −c n_i·n_{i+1}; its gradient at α = 0 is the linear term.
        const std::size_t ip = (i + n - 1) % n, in = (i + 1) % n;
        const double coupling = c * Dot(ref.normal[i], ref.normal[in]);
        h.coeffRef(i, i) += 2.0 * c;
        h.coeffRef(i, in) -= coupling;
        h.coeffRef(in, i) -= coupling;
        linear[i] += c * (Dot(ref.position[i] - ref.position[ip], ref.normal[i]) -
                          Dot(ref.position[in] - ref.position[i], ref.normal[i]));
      }
    }
    qp.hessian = h / scale;
    qp.linear = linear / scale;
    Eigen::VectorXd next = alpha;
    const BoxQpSummary summary = solver.Solve(qp, next);
    out.qp_iterations += summary.iterations;
    ++out.iterations;
    if (summary.status != BoxQpStatus::kConverged) {
      out.qp_failed = true;
      out.message = fmt::format("QP of iteration {}: {}", out.iterations, summary.message);
      return out;
    }
    // Gauss–Newton safeguard: the linear model may overshoot the true objective; back off along
    // the step (the box is convex, so every point of the step is feasible).
    double next_objective = true_objective(next);
    for (int halving = 0; halving < 20 && next_objective > objective; ++halving) {
      next = 0.5 * (alpha + next);
      next_objective = true_objective(next);
    }
    const Eigen::VectorXd predicted = curvature + jacobian * (next - alpha);
    double error = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      error = std::max(error, std::abs(predicted[i] - CurvatureAt(ref, Span(next), i).value));
    }
    out.curvature_error = error;
    alpha = next;
    objective = std::min(objective, next_objective);
    if (out.iterations >= min_iterations && error < options.curvature_error_tolerance) {
      out.converged = true;
      break;
    }
  }
  return out;
}

}  // namespace

MinCurvatureResult OptimizeMinimumCurvature(const Track& track, const MinCurvatureOptions& options,
                                            std::span<const double> initial_offset) {
  const auto t0 = std::chrono::steady_clock::now();
  MinCurvatureResult result;
  if (std::string error = Validate(options); !error.empty()) {
    result.message = error;
    return result;
  }
  const double length = track.Length();
  const auto n = static_cast<std::size_t>(std::max(8.0, std::round(length / options.step)));
  if (n > 1000000) {
    result.message = fmt::format("step: {} m gives {} points on a {:.0f} m track; too many",
                                 options.step, n, length);
    return result;
  }
  Grid fine;
  if (std::string error = MakeGrid(track, n, options, fine); !error.empty()) {
    result.status = MinCurvatureStatus::kTrackTooNarrow;
    result.message = error;
    return result;
  }

  // α = 0 (the centerline) unless the corridor excludes it. With coarsening, the start is the
  // solution on a grid `coarsening` times coarser, interpolated: the active-set QP on the fine
  // grid then only adjusts a nearly right set of touching points instead of finding them from
  // scratch, and the coarse problem is both smaller and better conditioned (the Hessian's
  // condition grows as N⁴).
  Eigen::VectorXd alpha = Eigen::VectorXd::Zero(n);
  const std::size_t n_coarse = n / static_cast<std::size_t>(options.coarsening);
  if (initial_offset.empty() && options.coarsening > 1 && n_coarse >= 32) {
    Grid coarse;
    Eigen::VectorXd alpha_coarse = Eigen::VectorXd::Zero(n_coarse);
    if (MakeGrid(track, n_coarse, options, coarse).empty()) {
      alpha_coarse = alpha_coarse.cwiseMax(coarse.lower).cwiseMin(coarse.upper);
      const GaussNewtonSummary c = GaussNewton(coarse, options, 1, alpha_coarse);
      result.qp_iterations += c.qp_iterations;
      if (!c.qp_failed) {
        const double spacing = length / static_cast<double>(n_coarse);
        for (std::size_t i = 0; i < n; ++i) {
          const double u = fine.s[i] / spacing;
          const auto k = static_cast<std::size_t>(u);
          const double w = u - static_cast<double>(k);
          alpha[i] = (1.0 - w) * alpha_coarse[k % n_coarse] + w * alpha_coarse[(k + 1) % n_coarse];
        }
      }
    }
  }
  if (!initial_offset.empty()) {
    if (initial_offset.size() != n) {
      result.message = fmt::format("initial offset: {} values for a grid of {} points",
                                   initial_offset.size(), n);
      return result;
    }
    alpha = Eigen::Map<const Eigen::VectorXd>(initial_offset.data(), static_cast<Eigen::Index>(n));
  }
  alpha = alpha.cwiseMax(fine.lower).cwiseMin(fine.upper);
  GaussNewtonSummary gn = GaussNewton(fine, options, options.min_iterations, alpha);
  result.iterations = gn.iterations;
  result.qp_iterations += gn.qp_iterations;
  result.curvature_error = gn.curvature_error;

  // The bounds hold at the reference points; the spline through them can bulge past a bound in
  // between, in tight corners: tighten them there (TightenBoundsToSpline) and re-solve.
  const double keep_out = 0.5 * options.vehicle_width + options.safety_margin;
  for (int pass = 0; pass < options.bound_refinements && !gn.qp_failed; ++pass) {
    const bool tightened =
        TightenBoundsToSpline(track, fine.ref, Span(alpha), keep_out, options.step,
                              {fine.lower.data(), n}, {fine.upper.data(), n});
    if (!tightened) break;
    alpha = alpha.cwiseMax(fine.lower).cwiseMin(fine.upper);
    gn = GaussNewton(fine, options, 1, alpha);
    result.iterations += gn.iterations;
    result.qp_iterations += gn.qp_iterations;
    result.curvature_error = gn.curvature_error;
  }
  if (gn.qp_failed) {
    result.status = MinCurvatureStatus::kSolverFailed;
    result.message = gn.message;
    return result;
  }
  result.status =
      gn.converged ? MinCurvatureStatus::kConverged : MinCurvatureStatus::kMaxIterations;
  result.s_reference = fine.s;
  result.lower.assign(fine.lower.data(), fine.lower.data() + n);
  result.upper.assign(fine.upper.data(), fine.upper.data() + n);
  result.sum_squared_curvature = SumSquaredCurvature(fine.ref, alpha);
  result.offset.assign(alpha.data(), alpha.data() + n);
  result.points.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    result.points[i] = fine.ref.position[i] + alpha[i] * fine.ref.normal[i];
  }
  if (result.status == MinCurvatureStatus::kMaxIterations) {
    result.message =
        fmt::format("curvature error {:.3g} rad/m still above {:.3g} after {} iterations",
                    result.curvature_error, options.curvature_error_tolerance, result.iterations);
  }
  result.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace slipstream
