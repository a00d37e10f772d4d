#include "control/admm_qp.h"

#include <algorithm>
#include <cmath>

namespace slipstream {

AdmmSummary AdmmQpSolver::Solve(const DenseQp& qp, Eigen::VectorXd& x, Eigen::VectorXd& z,
                                Eigen::VectorXd& y) {
  AdmmSummary summary;
  const Eigen::Index n = qp.hessian.rows(), m = qp.constraints.rows();
  if (qp.hessian.cols() != n || qp.linear.size() != n || qp.constraints.cols() != n ||
      qp.lower.size() != m || qp.upper.size() != m) {
    summary.message = "dimensions of H, f, C and the bounds differ";
    return summary;
  }
  if (!qp.hessian.allFinite() || !qp.linear.allFinite() || !qp.constraints.allFinite()) {
    summary.message = "non-finite entry in H, f or C";
    return summary;
  }
  // Rows scaled to unit norm so one ρ suits accelerations, angles and speeds alike.
  row_scale_.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double norm = qp.constraints.row(i).norm();
    row_scale_[i] = norm > 0.0 ? 1.0 / norm : 1.0;
    if (!(qp.lower[i] <= qp.upper[i])) {
      summary.message = "lower bound above upper bound in constraint row " + std::to_string(i);
      return summary;
    }
  }
  scaled_c_ = row_scale_.asDiagonal() * qp.constraints;
  lower_ = row_scale_.cwiseProduct(qp.lower);
  upper_ = row_scale_.cwiseProduct(qp.upper);
  if (x.size() != n) x = Eigen::VectorXd::Zero(n);
  if (z.size() != m || y.size() != m) {
    z = (scaled_c_ * x).cwiseMax(lower_).cwiseMin(upper_);
    y = Eigen::VectorXd::Zero(m);
  } else {
    z = row_scale_.cwiseProduct(z);
    y = y.cwiseQuotient(row_scale_);
  }
  const double rho = options_.rho, sigma = options_.sigma, alpha = options_.alpha;
  kkt_ = qp.hessian;
  kkt_.diagonal().array() += sigma;
  kkt_.noalias() += rho * scaled_c_.transpose() * scaled_c_;
  llt_.compute(kkt_);
  if (llt_.info() != Eigen::Success) {
    summary.message = "H + σI + ρCᵀC is not positive definite";
    return summary;
  }
  Eigen::VectorXd x_tilde(n), z_tilde(m), z_previous(m), rhs(n), cx(m);
  summary.status = AdmmStatus::kMaxIterations;
  for (summary.iterations = 1; summary.iterations <= options_.max_iterations;
       ++summary.iterations) {
    rhs = sigma * x - qp.linear;
    rhs.noalias() += scaled_c_.transpose() * (rho * z - y);
    x_tilde = llt_.solve(rhs);
    z_tilde.noalias() = scaled_c_ * x_tilde;
    x = alpha * x_tilde + (1.0 - alpha) * x;
    z_previous = z;
    const Eigen::VectorXd relaxed = alpha * z_tilde + (1.0 - alpha) * z_previous;
    z = (relaxed + y / rho).cwiseMax(lower_).cwiseMin(upper_);
    y += rho * (relaxed - z);
    if (summary.iterations % 5 == 0 || summary.iterations == options_.max_iterations) {
      cx.noalias() = scaled_c_ * x;
      summary.primal_residual = (cx - z).lpNorm<Eigen::Infinity>();
      summary.dual_residual =
          (qp.hessian * x + qp.linear + scaled_c_.transpose() * y).lpNorm<Eigen::Infinity>();
      if (summary.primal_residual <= options_.tolerance &&
          summary.dual_residual <= options_.tolerance) {
        summary.status = AdmmStatus::kSolved;
        break;
      }
    }
  }
  summary.iterations = std::min(summary.iterations, options_.max_iterations);
  // Back to the caller's rows.
  z = z.cwiseQuotient(row_scale_);
  y = y.cwiseProduct(row_scale_);
  if (summary.status == AdmmStatus::kMaxIterations) {
    summary.message = "residuals above tolerance after the iteration limit";
  }
  return summary;
}

}  // namespace slipstream
