#include "optim/admm_qp.h"

#include <algorithm>
#include <cmath>

#include "optim/cholesky_solve.h"

namespace slipstream {

std::string Validate(const AdmmOptions& o) {
  if (!(o.rho > 0.0 && o.rho <= 1e6)) return "rho: must be in (0, 1e6]";
  if (!(o.sigma > 0.0 && o.sigma <= 1.0)) return "sigma: must be in (0, 1]";
  if (!(o.alpha > 0.0 && o.alpha < 2.0)) return "alpha: must be in (0, 2)";
  if (o.max_iterations < 1 || o.max_iterations > 100000) return "max_iterations: must be 1..100000";
  if (!(o.tolerance > 0.0 && o.tolerance < 1.0)) return "tolerance: must be in (0, 1)";
  return {};
}
namespace {

// out = C v, C by rows.
void MultiplyRows(const std::vector<int>& start, const std::vector<int>& column,
                  const std::vector<double>& value, const Eigen::VectorXd& v,
                  Eigen::VectorXd& out) {
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    double sum = 0.0;
    for (int e = start[i]; e < start[i + 1]; ++e) sum += value[e] * v[column[e]];
    out[i] = sum;
  }
}

// out = Cᵀ v, C by columns (the rows of Cᵀ).
void MultiplyTransposed(const std::vector<int>& column_start, const std::vector<int>& row,
                        const std::vector<double>& column_value, const Eigen::VectorXd& v,
                        Eigen::VectorXd& out) {
  for (Eigen::Index j = 0; j < out.size(); ++j) {
    double sum = 0.0;
    for (int e = column_start[j]; e < column_start[j + 1]; ++e) sum += column_value[e] * v[row[e]];
    out[j] = sum;
  }
}

}  // namespace

AdmmSummary AdmmQpSolver::Solve(const SparseQp& qp, Eigen::VectorXd& x, Eigen::VectorXd& z,
                                Eigen::VectorXd& y) {
  AdmmSummary summary;
  const Eigen::Index n = qp.hessian.rows(), m = qp.constraints.rows();
  if (qp.hessian.cols() != n || qp.linear.size() != n || qp.constraints.cols() != n ||
      qp.lower.size() != m || qp.upper.size() != m) {
    summary.message = "dimensions of H, f, C and the bounds differ";
    return summary;
  }
  const Eigen::SparseMatrix<double, Eigen::RowMajor>* c = &qp.constraints;
  if (!c->isCompressed()) {
    compressed_ = qp.constraints;
    compressed_.makeCompressed();
    c = &compressed_;
  }
  const int entries = static_cast<int>(c->nonZeros());
  const double* raw_value = c->valuePtr();
  if (!qp.hessian.allFinite() || !qp.linear.allFinite() ||
      !Eigen::Map<const Eigen::VectorXd>(raw_value, entries).allFinite()) {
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
  // C's layout by columns, from its pattern by rows. An MPC solves C of one pattern step after
  // step: this runs only when the pattern differs from the last solve's.
  const int* outer = c->outerIndexPtr();
  const int* inner = c->innerIndexPtr();
  if (static_cast<Eigen::Index>(row_start_.size()) != m + 1 ||
      static_cast<Eigen::Index>(column_start_.size()) != n + 1 ||
      !std::equal(row_start_.begin(), row_start_.end(), outer) ||
      !std::equal(column_.begin(), column_.end(), inner, inner + entries)) {
    for (Eigen::Index i = 0; i < m; ++i) {
      for (int e = outer[i] + 1; e < outer[i + 1]; ++e) {
        if (inner[e] <= inner[e - 1]) {
          row_start_.clear();
          summary.message = "columns of constraint row " + std::to_string(i) + " not ascending";
          return summary;
        }
      }
    }
    row_start_.assign(outer, outer + m + 1);
    column_.assign(inner, inner + entries);
    column_start_.assign(static_cast<std::size_t>(n + 1), 0);
    for (int e = 0; e < entries; ++e) ++column_start_[static_cast<std::size_t>(column_[e] + 1)];
    for (Eigen::Index j = 0; j < n; ++j) column_start_[j + 1] += column_start_[j];
    row_.resize(static_cast<std::size_t>(entries));
    column_entry_.resize(static_cast<std::size_t>(entries));
    std::vector<int> next(column_start_.begin(), column_start_.end() - 1);
    for (Eigen::Index i = 0; i < m; ++i) {  // rows in order: each column's rows come ascending
      for (int e = row_start_[i]; e < row_start_[i + 1]; ++e) {
        const int slot = next[static_cast<std::size_t>(column_[e])]++;
        row_[slot] = static_cast<int>(i);
        column_entry_[slot] = e;
      }
    }
    value_.resize(static_cast<std::size_t>(entries));
    column_value_.resize(static_cast<std::size_t>(entries));
  }
  // Column-scaled, then each row to unit norm.
  row_scale_.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    double norm2 = 0.0;
    for (int e = row_start_[i]; e < row_start_[i + 1]; ++e) {
      value_[e] = raw_value[e] * column_scale_[column_[e]];
      norm2 += value_[e] * value_[e];
    }
    row_scale_[i] = norm2 > 0.0 ? 1.0 / std::sqrt(norm2) : 1.0;
    for (int e = row_start_[i]; e < row_start_[i + 1]; ++e) value_[e] *= row_scale_[i];
  }
  for (int e = 0; e < entries; ++e) column_value_[e] = value_[column_entry_[e]];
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
    if (llt_.info() != Eigen::Success) return false;
    inverse_diagonal_ = llt_.matrixLLT().diagonal().cwiseInverse();
    return true;
  };
  if (!factor()) {
    summary.message = "H + σI + ρCᵀC is not positive definite";
    return summary;
  }
  x_tilde_.resize(n);
  hx_.resize(n);
  cty_.resize(n);
  cx_.resize(m);
  w_.resize(m);
  MultiplyRows(row_start_, column_, value_, x, cx_);
  Eigen::VectorXd& x_tilde = x_tilde_;
  Eigen::VectorXd& w = w_;
  Eigen::VectorXd& cx = cx_;
  Eigen::VectorXd& hx = hx_;
  Eigen::VectorXd& cty = cty_;
  const int* start = row_start_.data();
  const int* column = column_.data();
  const double* value = value_.data();
  const int* column_start = column_start_.data();
  const int* row = row_.data();
  const double* column_value = column_value_.data();
  summary.status = AdmmStatus::kMaxIterations;
  double inverse_rho = 1.0 / rho;
  for (summary.iterations = 1; summary.iterations <= options_.max_iterations;
       ++summary.iterations) {
    // OSQP's iteration (Stellato et al. 2020, Algorithm 1), its vector steps fused into one pass
    // over C's rows before the solve and one after:
    //   (H + σI + ρCᵀC) x̃ = σx − f + Cᵀ(ρz − y),  z̃ = C x̃,
    //   x ← αx̃ + (1−α)x,  z⁺ = Π(αz̃ + (1−α)z + y/ρ),  y ← y + ρ(αz̃ + (1−α)z − z⁺).
    w = rho * z - y;
    for (Eigen::Index j = 0; j < n; ++j) {
      double sum = sigma * x[j] - linear_[j];
      for (int e = column_start[j]; e < column_start[j + 1]; ++e) {
        sum += column_value[e] * w[row[e]];
      }
      x_tilde[j] = sum;  // the right-hand side, solved in place below
    }
    SolveCholesky(llt_.matrixLLT(), inverse_diagonal_, x_tilde);
    // C x follows x (x ← αx̃ + (1−α)x, so Cx ← αz̃ + (1−α)Cx): the primal residual of every
    // iterate for m operations, where computing it costs a product with C.
    double primal = 0.0, cx_norm = 0.0, z_norm = 0.0;
    for (Eigen::Index i = 0; i < m; ++i) {
      double z_tilde = 0.0;
      for (int e = start[i]; e < start[i + 1]; ++e) z_tilde += value[e] * x_tilde[column[e]];
      const double relaxed = alpha * z_tilde + (1.0 - alpha) * z[i];
      const double projected = std::clamp(relaxed + y[i] * inverse_rho, lower_[i], upper_[i]);
      y[i] += rho * (relaxed - projected);
      z[i] = projected;
      cx[i] = alpha * z_tilde + (1.0 - alpha) * cx[i];
      primal = std::max(primal, std::abs(cx[i] - projected));
      cx_norm = std::max(cx_norm, std::abs(cx[i]));
      z_norm = std::max(z_norm, std::abs(projected));
    }
    x = alpha * x_tilde + (1.0 - alpha) * x;
    // The full test (the dual residual needs H x and Cᵀy) when the primal one passes, and every
    // 5th iteration for the ρ update's residuals.
    const bool primal_passes = primal <= options_.tolerance * (1.0 + std::max(cx_norm, z_norm));
    if (primal_passes || summary.iterations % 5 == 0 ||
        summary.iterations == options_.max_iterations) {
      // OSQP's stopping rule: absolute plus relative to the size of the terms, on C x afresh.
      MultiplyRows(row_start_, column_, value_, x, cx);
      hx.noalias() = hessian_ * x;
      MultiplyTransposed(column_start_, row_, column_value_, y, cty);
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
          inverse_rho = 1.0 / rho;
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
