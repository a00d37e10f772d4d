#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string>
#include <vector>

namespace slipstream {

/// min ½ xᵀ H x + fᵀ x  subject to  lower ≤ C x ≤ upper (dense; a bound row may be ±inf).
struct DenseQp {
  Eigen::MatrixXd hessian;
  Eigen::VectorXd linear;
  Eigen::MatrixXd constraints;  ///< C
  Eigen::VectorXd lower, upper;
};

struct AdmmOptions {
  /// Penalty of the constraint rows (after the scaling) at the first solve; adapted as it runs
  /// (OSQP's rule) and kept for the next solve.
  double rho = 0.01;
  double sigma = 1e-6;  ///< proximal term, keeps the linear system definite
  double alpha = 1.6;   ///< over-relaxation
  int max_iterations = 400;
  /// On the primal and dual residuals (∞-norm), absolute and relative (OSQP's ε_abs = ε_rel).
  double tolerance = 1e-3;
};

enum class AdmmStatus { kSolved, kMaxIterations, kInvalidInput };

struct AdmmSummary {
  AdmmStatus status = AdmmStatus::kInvalidInput;
  std::string message;
  int iterations = 0;
  int factorizations = 0;
  double rho = 0.0;  ///< at the end
  double primal_residual = 0.0;
  double dual_residual = 0.0;
};

/// The ADMM of OSQP (Stellato et al. 2020, "OSQP: an operator splitting solver for quadratic
/// programs", Math. Prog. Comp. 12) for the MPC's small QPs: one dense Cholesky of
/// H + σI + ρ CᵀC per solve, then triangular solves and products with C only. C comes dense but
/// is kept as compressed rows inside (the MPC's rows are bounds, differences and cumulative sums:
/// under a tenth of C is non-zero), so CᵀC and the two products per iteration cost its non-zeros.
/// Warm-startable: keep x, z, y between solves (moved on in time for a receding horizon).
class AdmmQpSolver {
 public:
  explicit AdmmQpSolver(AdmmOptions options = {}) : options_(options) {}
  /// x (n), z (m, the constraint values) and y (m, multipliers) are the start and the result;
  /// resized and zeroed when their sizes do not match the problem.
  AdmmSummary Solve(const DenseQp& qp, Eigen::VectorXd& x, Eigen::VectorXd& z, Eigen::VectorXd& y);
  /// The next solve starts from options.rho again (the penalty is otherwise kept between solves).
  void ResetPenalty() { rho_ = 0.0; }

 private:
  AdmmOptions options_;
  double rho_ = 0.0;
  // Work buffers, kept so that a solve allocates nothing after the first of its size.
  Eigen::MatrixXd hessian_, ctc_, kkt_;
  // C in compressed sparse rows: row i is entries [row_start_[i], row_start_[i + 1]); the
  // pattern and raw values are those of c_, the last C solved; value_ holds them scaled.
  Eigen::MatrixXd c_;
  std::vector<int> row_start_, column_;
  std::vector<double> raw_value_, value_;
  Eigen::VectorXd column_scale_, row_scale_, linear_, lower_, upper_;
  Eigen::VectorXd x_tilde_, rhs_, cx_, hx_, cty_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace slipstream
