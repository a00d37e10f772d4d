#include "optim/box_qp.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace slipstream {
namespace {

double Objective(const BoxQpProblem& p, const Eigen::VectorXd& x) {
  return 0.5 * x.dot(p.hessian * x) + p.linear.dot(x);
}

Eigen::VectorXd Project(const BoxQpProblem& p, const Eigen::VectorXd& x) {
  return x.cwiseMax(p.lower).cwiseMin(p.upper);
}

std::string CheckInput(const BoxQpProblem& p, const Eigen::VectorXd& x) {
  const Eigen::Index n = p.hessian.rows();
  if (p.hessian.cols() != n || p.linear.size() != n || p.lower.size() != n || p.upper.size() != n ||
      x.size() != n) {
    return "dimensions of the Hessian, linear term, bounds and start point differ";
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(p.linear[i]) || std::isnan(p.lower[i]) || std::isnan(p.upper[i]) ||
        !std::isfinite(x[i])) {
      return "non-finite linear term, bound or start point at index " + std::to_string(i);
    }
    if (p.lower[i] > p.upper[i])
      return "lower bound above upper bound at index " + std::to_string(i);
  }
  for (int k = 0; k < p.hessian.outerSize(); ++k) {
    bool has_diagonal = false;
    for (Eigen::SparseMatrix<double>::InnerIterator it(p.hessian, k); it; ++it) {
      if (!std::isfinite(it.value())) return "non-finite Hessian entry";
      has_diagonal = has_diagonal || it.row() == it.col();
    }
    if (!has_diagonal) return "Hessian pattern lacks diagonal entry " + std::to_string(k);
  }
  return {};
}

bool SamePattern(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros()) return false;
  return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

}  // namespace

bool BoxQpSolver::SolveFace(const Eigen::SparseMatrix<double>& h, const BoxQpProblem& problem,
                            const std::vector<signed char>& bound, const Eigen::VectorXd& x,
                            Eigen::VectorXd& target, BoxQpSummary& summary) {
  // Fixed variables become identity rows and columns (so the pattern, and its symbolic
  // factorization, never change); their coupling to the free ones moves to the right side.
  const Eigen::Index n = h.rows();
  rhs_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) rhs_[i] = bound[i] != 0 ? x[i] : -problem.linear[i];
  std::copy(h.valuePtr(), h.valuePtr() + h.nonZeros(), reduced_.valuePtr());
  for (int k = 0; k < reduced_.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(reduced_, k); it; ++it) {
      const bool row_fixed = bound[it.row()] != 0, col_fixed = bound[it.col()] != 0;
      if (!row_fixed && col_fixed) rhs_[it.row()] -= it.value() * x[it.col()];
      if (row_fixed || col_fixed) it.valueRef() = it.row() == it.col() ? 1.0 : 0.0;
    }
  }
  ldlt_.factorize(reduced_);
  ++summary.factorizations;
  if (ldlt_.info() != Eigen::Success || (ldlt_.vectorD().array() <= 0.0).any()) {
    summary.status = BoxQpStatus::kNotPositiveDefinite;
    summary.message = "the Hessian restricted to the free variables is not positive definite";
    return false;
  }
  target = ldlt_.solve(rhs_);
  return true;
}

BoxQpSummary BoxQpSolver::Solve(const BoxQpProblem& problem, Eigen::VectorXd& x) {
  BoxQpSummary summary;
  if (std::string error = CheckInput(problem, x); !error.empty()) {
    summary.message = error;
    return summary;
  }
  Eigen::SparseMatrix<double> h = problem.hessian;
  h.makeCompressed();
  if (!pattern_ready_ || !SamePattern(h, reduced_)) {
    reduced_ = h;
    ldlt_.analyzePattern(reduced_);
    pattern_ready_ = true;
  }
  const Eigen::Index n = h.rows();
  x = Project(problem, x);
  std::vector<signed char> bound(static_cast<std::size_t>(n), 0);
  Eigen::VectorXd target(n);
  summary.status = BoxQpStatus::kMaxIterations;

  // Primal active set (Nocedal & Wright, Numerical Optimization, 2nd ed., Algorithm 16.3): the
  // working set holds variables fixed on a bound; each iteration minimises over the others, walks
  // toward that minimum until a free variable meets a bound (it joins the set), and at the minimum
  // releases the bound whose multiplier is most negative. The objective falls at every step, so it
  // cannot cycle — unlike primal-dual active-set methods, which do cycle on the fourth-order
  // (non-M-matrix) Hessians of curvature objectives. The start's bounds that the gradient pushes
  // against form the first working set, so a warm start resumes with the previous solution's.
  {
    Eigen::VectorXd gradient = h * x + problem.linear;
    for (Eigen::Index i = 0; i < n; ++i) {
      bound[i] = (x[i] <= problem.lower[i] && gradient[i] > 0.0)   ? -1
                 : (x[i] >= problem.upper[i] && gradient[i] < 0.0) ? 1
                                                                   : 0;
    }
    while (summary.iterations < options_.max_iterations) {
      ++summary.iterations;
      if (!SolveFace(h, problem, bound, x, target, summary)) return summary;
      // Longest step toward the face's minimum that stays in the box.
      double t = 1.0;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (bound[i] != 0) continue;
        const double move = target[i] - x[i];
        if (target[i] < problem.lower[i]) t = std::min(t, (problem.lower[i] - x[i]) / move);
        if (target[i] > problem.upper[i]) t = std::min(t, (problem.upper[i] - x[i]) / move);
      }
      t = std::max(t, 0.0);
      bool added = false;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (bound[i] != 0) continue;
        x[i] += t * (target[i] - x[i]);
        if (t >= 1.0) continue;
        if (x[i] <= problem.lower[i] + 1e-12 * (1.0 + std::abs(problem.lower[i]))) {
          x[i] = problem.lower[i];
          bound[i] = -1;
          added = true;
        } else if (x[i] >= problem.upper[i] - 1e-12 * (1.0 + std::abs(problem.upper[i]))) {
          x[i] = problem.upper[i];
          bound[i] = 1;
          added = true;
        }
      }
      if (added) continue;
      // At the face's minimum. One release at a time, the most negative multiplier (a lower
      // bound's is g_i, an upper bound's −g_i): releasing several at once can send one straight
      // back out through its bound, a zero step that re-adds it.
      gradient = h * x + problem.linear;
      Eigen::Index release = -1;
      double most_negative = -options_.tolerance;
      for (Eigen::Index i = 0; i < n; ++i) {
        const double multiplier = bound[i] < 0 ? gradient[i] : bound[i] > 0 ? -gradient[i] : 0.0;
        if (multiplier < most_negative) {
          most_negative = multiplier;
          release = i;
        }
      }
      if (release < 0) {
        summary.status = BoxQpStatus::kConverged;
        break;
      }
      bound[release] = 0;
    }
  }

  x = Project(problem, x);
  const Eigen::VectorXd gradient = h * x + problem.linear;
  summary.projected_gradient = (x - Project(problem, x - gradient)).lpNorm<Eigen::Infinity>();
  summary.objective = Objective(problem, x);
  summary.active_bounds = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    summary.active_bounds += (x[i] <= problem.lower[i] || x[i] >= problem.upper[i]) ? 1 : 0;
  }
  if (summary.status == BoxQpStatus::kMaxIterations) {
    summary.message =
        fmt::format("the working set still changed after {} iterations (projected gradient {:.3g})",
                    options_.max_iterations, summary.projected_gradient);
  }
  return summary;
}

}  // namespace slipstream
