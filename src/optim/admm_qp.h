#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

namespace slipstream {

/// min ½ xᵀ H x + fᵀ x  subject to  lower ≤ C x ≤ upper (a bound row may be ±inf). H is dense;
/// C is sparse, in compressed rows (the MPC's rows are bounds, differences and cumulative sums:
/// under a tenth of a dense C is non-zero). Entries stored in C count as its pattern, zeros
/// included; a row's columns must be ascending (as Eigen keeps them after insertBack in order,
/// setFromTriplets or makeCompressed).
struct SparseQp {
  Eigen::MatrixXd hessian;
  Eigen::VectorXd linear;
  Eigen::SparseMatrix<double, Eigen::RowMajor> constraints;  ///< C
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

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("rho", rho);
    a.Visit("sigma", sigma);
    a.Visit("alpha", alpha);
    a.Visit("max_iterations", max_iterations);
    a.Visit("tolerance", tolerance);
  }
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const AdmmOptions& options);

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
/// H + σI + ρ CᵀC per solve, then triangular solves and products with C only, which cost its
/// non-zeros. C x reads C by rows; Cᵀ w reads a copy of C by columns, so that each entry of the
/// result is one running sum (a scatter into it by rows would wait on every store). The copy's
/// layout is rebuilt only when C's pattern changes. The stopping test is OSQP's, taken at the first
/// iterate that meets it: C x is carried along with x, so the primal residual costs m operations
/// per iteration, and the full test (H x, Cᵀy) runs when that passes or every 5th iteration (the
/// ρ update's). The triangular solves are SolveCholesky's. Warm-startable: keep x, z, y between
/// solves (moved on in time for a receding horizon).
class AdmmQpSolver {
 public:
  explicit AdmmQpSolver(AdmmOptions options = {}) : options_(options) {}
  /// x (n), z (m, the constraint values) and y (m, multipliers) are the start and the result;
  /// resized and zeroed when their sizes do not match the problem.
  AdmmSummary Solve(const SparseQp& qp, Eigen::VectorXd& x, Eigen::VectorXd& z, Eigen::VectorXd& y);
  /// The next solve starts from options.rho again (the penalty is otherwise kept between solves).
  void ResetPenalty() { rho_ = 0.0; }

 private:
  AdmmOptions options_;
  double rho_ = 0.0;
  // Work buffers, kept so that a solve allocates nothing after the first of its size.
  Eigen::MatrixXd hessian_, ctc_, kkt_;
  // C scaled, in compressed rows: row i is entries [row_start_[i], row_start_[i + 1]) of
  // column_ / value_. By columns: column j is entries [column_start_[j], column_start_[j + 1]) of
  // row_ / column_value_, rows ascending; column_entry_ maps each to its entry by rows.
  std::vector<int> row_start_, column_, column_start_, row_, column_entry_;
  std::vector<double> value_, column_value_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> compressed_;  // C when it came uncompressed
  Eigen::VectorXd column_scale_, row_scale_, linear_, lower_, upper_;
  Eigen::VectorXd x_tilde_, cx_, hx_, cty_, w_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd inverse_diagonal_;  // of llt_'s factor
};

}  // namespace slipstream
