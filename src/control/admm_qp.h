#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string>

namespace slipstream {

/// min ½ xᵀ H x + fᵀ x  subject to  lower ≤ C x ≤ upper (dense; a bound row may be ±inf).
struct DenseQp {
  Eigen::MatrixXd hessian;
  Eigen::VectorXd linear;
  Eigen::MatrixXd constraints;  ///< C
  Eigen::VectorXd lower, upper;
};

struct AdmmOptions {
  double rho = 0.1;     ///< penalty of the constraint rows (after their scaling to unit norm)
  double sigma = 1e-6;  ///< proximal term, keeps the linear system definite
  double alpha = 1.6;   ///< over-relaxation
  int max_iterations = 400;
  double tolerance = 1e-4;  ///< on the primal and dual residuals (∞-norm)
};

enum class AdmmStatus { kSolved, kMaxIterations, kInvalidInput };

struct AdmmSummary {
  AdmmStatus status = AdmmStatus::kInvalidInput;
  std::string message;
  int iterations = 0;
  double primal_residual = 0.0;
  double dual_residual = 0.0;
};

/// The ADMM of OSQP (Stellato et al. 2020, "OSQP: an operator splitting solver for quadratic
/// programs", Math. Prog. Comp. 12), dense, for the MPC's small QPs: one Cholesky of
/// H + σI + ρ CᵀC per solve, then matrix–vector products only. Warm-startable: keep x, z, y
/// between solves (shifted by one step for a receding horizon).
class AdmmQpSolver {
 public:
  explicit AdmmQpSolver(AdmmOptions options = {}) : options_(options) {}
  /// x (n), z (m, the constraint values) and y (m, multipliers) are the start and the result;
  /// resized and zeroed when their sizes do not match the problem.
  AdmmSummary Solve(const DenseQp& qp, Eigen::VectorXd& x, Eigen::VectorXd& z,
                    Eigen::VectorXd& y);

 private:
  AdmmOptions options_;
  Eigen::MatrixXd scaled_c_, kkt_;
  Eigen::VectorXd row_scale_, lower_, upper_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace slipstream
