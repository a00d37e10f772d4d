#include "control/admm_qp.h"

#include <algorithm>
#include <cmath>

namespace slipstream {
namespace {

// out = C v and out = Cᵀ v for C in compressed sparse rows.
void MultiplyRows(const std::vector<int>& start, const std::vector<int>& column,
                  const std::vector<double>& value, const Eigen::VectorXd& v,
                  Eigen::VectorXd& out) {
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    double sum = 0.0;
    for (int e = start[i]; e < start[i + 1]; ++e) sum += value[e] * v[column[e]];
    out[i] = sum;
  }
}

void MultiplyTransposed(const std::vector<int>& start, const std::vector<int>& column,
                        const std::vector<double>& value, const Eigen::VectorXd& v,
                        Eigen::VectorXd& out) {
  out.setZero();
  for (Eigen::Index i = 0; i + 1 < static_cast<Eigen::Index>(start.size()); ++i) {
    const double vi = v[i];
    for (int e = start[i]; e < start[i + 1]; ++e) out[column[e]] += value[e] * vi;
  }
}

}  // namespace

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
  // Variables scaled to a unit Hessian diagonal (x = D x'), then constraint rows to unit norm, so
  // that one ρ suits accelerations, angles and speeds alike (a one-pass form of OSQP's Ruiz
  // equilibration).
  column_scale_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = qp.hessian(i, i);
    column_scale_[i] = d > 0.0 ? 1.0 / std::sqrt(d) : 1.0;
  }
  hessian_ = column_scale_.asDiagonal() * qp.hessian * column_scale_.asDiagonal();
  linear_ = column_scale_.cwiseProduct(qp.linear);
  for (Eigen::Index i = 0; i < m; ++i) {
    if (!(qp.lower[i] <= qp.upper[i])) {
      summary.message = "lower bound above upper bound in constraint row " + std::to_string(i);
      return summary;
    }
  }
  // C's non-zeros in compressed rows. An MPC solves the same C (or one of the same pattern) step
  // after step: the scan of the dense C for its pattern, the costliest part of the setup, runs
  // only when C differs from the last solve's.
  if (c_.rows() != m || c_.cols() != n || c_ != qp.constraints) {
    c_ = qp.constraints;
    row_start_.assign(1, 0);
    column_.clear();
    raw_value_.clear();
    for (Eigen::Index i = 0; i < m; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        const double c = qp.constraints(i, j);
        if (c == 0.0) continue;
        column_.push_back(static_cast<int>(j));
        raw_value_.push_back(c);
      }
      row_start_.push_back(static_cast<int>(raw_value_.size()));
    }
    value_.resize(raw_value_.size());
  }
  // Column-scaled, then each row to unit norm.
  row_scale_.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    double norm2 = 0.0;
    for (int e = row_start_[i]; e < row_start_[i + 1]; ++e) {
      value_[e] = raw_value_[e] * column_scale_[column_[e]];
      norm2 += value_[e] * value_[e];
    }
    row_scale_[i] = norm2 > 0.0 ? 1.0 / std::sqrt(norm2) : 1.0;
    for (int e = row_start_[i]; e < row_start_[i + 1]; ++e) value_[e] *= row_scale_[i];
  }
  lower_ = row_scale_.cwiseProduct(qp.lower);
  upper_ = row_scale_.cwiseProduct(qp.upper);
  if (x.size() != n) x = Eigen::VectorXd::Zero(n);
  x = x.cwiseQuotient(column_scale_);
  if (z.size() != m || y.size() != m) {
    z.resize(m);
    MultiplyRows(row_start_, column_, value_, x, z);
    z = z.cwiseMax(lower_).cwiseMin(upper_);
    y = Eigen::VectorXd::Zero(m);
  } else {
    z = row_scale_.cwiseProduct(z);
    y = y.cwiseQuotient(row_scale_);
  }
  if (!(rho_ > 0.0)) rho_ = options_.rho;
  double rho = rho_;
  const double sigma = options_.sigma, alpha = options_.alpha;
  // CᵀC does not depend on ρ: once per solve, however often ρ changes. Only its lower triangle:
  // the Cholesky reads nothing else (a row's columns are ascending, so b ≤ a is below the
  // diagonal), and the MPC's cumulative speed rows make this the costliest loop of the setup.
  ctc_.setZero(n, n);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (int a = row_start_[i]; a < row_start_[i + 1]; ++a) {
      for (int b = row_start_[i]; b <= a; ++b) {
        ctc_(column_[a], column_[b]) += value_[a] * value_[b];
      }
    }
  }
  const auto factor = [&] {
    kkt_ = hessian_ + rho * ctc_;  // correct in its lower triangle, all that LLT reads
    kkt_.diagonal().array() += sigma;
    llt_.compute(kkt_);
    ++summary.factorizations;
    return llt_.info() == Eigen::Success;
  };
  if (!factor()) {
    summary.message = "H + σI + ρCᵀC is not positive definite";
    return summary;
  }
  x_tilde_.resize(n);
  rhs_.resize(n);
  hx_.resize(n);
  cty_.resize(n);
  cx_.resize(m);
  Eigen::VectorXd& x_tilde = x_tilde_;
  Eigen::VectorXd& rhs = rhs_;
  Eigen::VectorXd& cx = cx_;
  Eigen::VectorXd& hx = hx_;
  Eigen::VectorXd& cty = cty_;
  const int* start = row_start_.data();
  const int* column = column_.data();
  const double* value = value_.data();
  summary.status = AdmmStatus::kMaxIterations;
  for (summary.iterations = 1; summary.iterations <= options_.max_iterations;
       ++summary.iterations) {
    // OSQP's iteration (Stellato et al. 2020, Algorithm 1), its vector steps fused into one pass
    // over C's rows before the solve and one after:
    //   (H + σI + ρCᵀC) x̃ = σx − f + Cᵀ(ρz − y),  z̃ = C x̃,
    //   x ← αx̃ + (1−α)x,  z⁺ = Π(αz̃ + (1−α)z + y/ρ),  y ← y + ρ(αz̃ + (1−α)z − z⁺).
    rhs = sigma * x - linear_;
    for (Eigen::Index i = 0; i < m; ++i) {
      const double w = rho * z[i] - y[i];
      for (int e = start[i]; e < start[i + 1]; ++e) rhs[column[e]] += value[e] * w;
    }
    x_tilde = rhs;
    llt_.solveInPlace(x_tilde);
    for (Eigen::Index i = 0; i < m; ++i) {
      double z_tilde = 0.0;
      for (int e = start[i]; e < start[i + 1]; ++e) z_tilde += value[e] * x_tilde[column[e]];
      const double relaxed = alpha * z_tilde + (1.0 - alpha) * z[i];
      const double projected = std::clamp(relaxed + y[i] / rho, lower_[i], upper_[i]);
      y[i] += rho * (relaxed - projected);
      z[i] = projected;
    }
    x = alpha * x_tilde + (1.0 - alpha) * x;
    if (summary.iterations % 5 == 0 || summary.iterations == options_.max_iterations) {
      // OSQP's stopping rule: absolute plus relative to the size of the terms.
      MultiplyRows(row_start_, column_, value_, x, cx);
      hx.noalias() = hessian_ * x;
      MultiplyTransposed(row_start_, column_, value_, y, cty);
      summary.primal_residual = (cx - z).lpNorm<Eigen::Infinity>();
      summary.dual_residual = (hx + linear_ + cty).lpNorm<Eigen::Infinity>();
      const double primal_tolerance =
          options_.tolerance *
          (1.0 + std::max(cx.lpNorm<Eigen::Infinity>(), z.lpNorm<Eigen::Infinity>()));
      const double dual_tolerance =
          options_.tolerance *
          (1.0 + std::max({hx.lpNorm<Eigen::Infinity>(), cty.lpNorm<Eigen::Infinity>(),
                           linear_.lpNorm<Eigen::Infinity>()}));
      if (summary.primal_residual <= primal_tolerance && summary.dual_residual <= dual_tolerance) {
        summary.status = AdmmStatus::kSolved;
        break;
      }
      // OSQP's ρ update: balance the relative residuals; refactor only for a change over 5×.
      if (summary.iterations % 25 == 0) {
        const double ratio = std::sqrt((summary.primal_residual / primal_tolerance) /
                                       std::max(summary.dual_residual / dual_tolerance, 1e-12));
        if (ratio > 5.0 || ratio < 0.2) {
          rho = std::clamp(rho * ratio, 1e-6, 1e6);
          if (!factor()) {
            summary.message = "H + σI + ρCᵀC is not positive definite";
            return summary;
          }
        }
      }
    }
  }
  rho_ = rho;
  summary.rho = rho;
  summary.iterations = std::min(summary.iterations, options_.max_iterations);
  // Back to the caller's variables and rows.
  x = x.cwiseProduct(column_scale_);
  z = z.cwiseQuotient(row_scale_);
  y = y.cwiseProduct(row_scale_);
  if (summary.status == AdmmStatus::kMaxIterations) {
    summary.message = "residuals above tolerance after the iteration limit";
  }
  return summary;
}

}  // namespace slipstream
