#pragma once

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

namespace slipstream {

/// min ½ xᵀ H x + fᵀ x  subject to  lower ≤ x ≤ upper, H symmetric positive definite and sparse.
struct BoxQpProblem {
  Eigen::SparseMatrix<double> hessian;  ///< H, both triangles stored
  Eigen::VectorXd linear;               ///< f
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
};

struct BoxQpOptions {
  /// Iterations (one factorization each). Each adds or releases one bound, so this must exceed
  /// the number of changes between the start's working set and the solution's.
  int max_iterations = 20000;
  /// A bound is released when its multiplier is below −tolerance.
  double tolerance = 1e-12;
};

enum class BoxQpStatus { kConverged, kMaxIterations, kNotPositiveDefinite, kInvalidInput };

struct BoxQpSummary {
  BoxQpStatus status = BoxQpStatus::kInvalidInput;
  std::string message;
  int iterations = 0;
  int factorizations = 0;
  int active_bounds = 0;   ///< variables on a bound at the solution
  double objective = 0.0;  ///< ½ xᵀ H x + fᵀ x at x
  double projected_gradient = 0.0;
};

/// Primal active-set solver for box-constrained QPs. Each iteration is one sparse LDLᵀ of H with
/// the fixed variables' rows and columns replaced by identity. The result is exact up to the
/// factorization's rounding: no tolerance on a gradient, which matters for the ill-conditioned
/// (fourth-order) Hessians of curvature objectives, where first-order and projected-Newton methods
/// crawl.
///
/// The solver keeps the sparsity pattern of H and its symbolic factorization between calls, so a
/// sequence of QPs with one pattern (the iterations of a sequential QP) factors numerically only.
class BoxQpSolver {
 public:
  explicit BoxQpSolver(BoxQpOptions options = {}) : options_(options) {}

  /// Solves from the start point x (projected onto the box first); x holds the solution.
  BoxQpSummary Solve(const BoxQpProblem& problem, Eigen::VectorXd& x);

 private:
  bool SolveFace(const Eigen::SparseMatrix<double>& h, const BoxQpProblem& problem,
                 const std::vector<signed char>& bound, const Eigen::VectorXd& x,
                 Eigen::VectorXd& target, BoxQpSummary& summary);

  BoxQpOptions options_;
  Eigen::VectorXd rhs_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt_;
  Eigen::SparseMatrix<double> reduced_;  // H with the fixed rows/columns replaced by identity
  bool pattern_ready_ = false;
};

}  // namespace slipstream
