#include "geometry/smoothing_spline.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "geometry/polyline.h"

namespace slipstream {

namespace {

// The Reinsch system for fixed knots: Q and R are built and the sparsity pattern of R + alpha QᵀQ
// analysed once; each alpha then costs one numeric factorisation.
class PeriodicSmoother {
 public:
  PeriodicSmoother(std::span<const double> knots, double period)
      : n_(static_cast<int>(knots.size())) {
    std::vector<double> h(static_cast<std::size_t>(n_));
    for (int k = 0; k < n_; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      h[uk] = (k + 1 < n_ ? knots[uk + 1] : period) - knots[uk];
    }
    // Q (n×n, column k is the second divided difference centred at knot k) and R (cyclic
    // tridiagonal).
    std::vector<Eigen::Triplet<double>> q_entries, r_entries;
    for (int k = 0; k < n_; ++k) {
      const int prev = (k + n_ - 1) % n_;
      const int next = (k + 1) % n_;
      const double hp = h[static_cast<std::size_t>(prev)];
      const double hk = h[static_cast<std::size_t>(k)];
      q_entries.emplace_back(prev, k, 1.0 / hp);
      q_entries.emplace_back(k, k, -1.0 / hp - 1.0 / hk);
      q_entries.emplace_back(next, k, 1.0 / hk);
      r_entries.emplace_back(k, k, (hp + hk) / 3.0);
      r_entries.emplace_back(k, next, hk / 6.0);
      r_entries.emplace_back(next, k, hk / 6.0);
    }
    q_.resize(n_, n_);
    r_.resize(n_, n_);
    q_.setFromTriplets(q_entries.begin(), q_entries.end());
    r_.setFromTriplets(r_entries.begin(), r_entries.end());
    qtq_ = Eigen::SparseMatrix<double>(q_.transpose() * q_);
    solver_.analyzePattern(Eigen::SparseMatrix<double>(r_ + qtq_));
  }

  void Factorize(double alpha) {
    solver_.factorize(Eigen::SparseMatrix<double>(r_ + alpha * qtq_));
  }

  // g = y - alpha Q γ with (R + alpha QᵀQ) γ = Qᵀ y, after Factorize(alpha).
  std::vector<double> Solve(std::span<const double> values, double alpha) const {
    const Eigen::Map<const Eigen::VectorXd> y(values.data(), n_);
    const Eigen::VectorXd gamma = solver_.solve(q_.transpose() * y);
    const Eigen::VectorXd g = y - alpha * (q_ * gamma);
    return {g.data(), g.data() + n_};
  }

 private:
  int n_;
  Eigen::SparseMatrix<double> q_, r_, qtq_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

}  // namespace

std::vector<double> SmoothPeriodic(std::span<const double> knots, std::span<const double> values,
                                   double period, double alpha) {
  if (alpha <= 0.0 || knots.size() < 3) return {values.begin(), values.end()};
  PeriodicSmoother smoother(knots, period);
  smoother.Factorize(alpha);
  return smoother.Solve(values, alpha);
}

std::vector<Vec2> SmoothClosedPolyline(std::span<const Vec2> points, double tolerance) {
  // A point repeated (consecutively, or the last equal to the first) would give the chord-length
  // parameter an interval of zero length and the smoother a singular system: smooth the distinct
  // points, and give each repeat its original's smoothed position.
  std::vector<Vec2> distinct;
  std::vector<std::size_t> index_of(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (distinct.empty() || Distance(points[i], distinct.back()) > 1e-9)
      distinct.push_back(points[i]);
    index_of[i] = distinct.size() - 1;
  }
  while (distinct.size() > 1 && Distance(distinct.back(), distinct.front()) <= 1e-9) {
    distinct.pop_back();
    for (std::size_t& j : index_of) {
      if (j >= distinct.size()) j = 0;
    }
  }
  if (distinct.size() != points.size()) {
    const std::vector<Vec2> smoothed = SmoothClosedPolyline(distinct, tolerance);
    std::vector<Vec2> out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = smoothed[index_of[i]];
    return out;
  }
  const std::size_t n = points.size();
  if (tolerance <= 0.0 || n < 4) return {points.begin(), points.end()};
  const ChordParametrisation p = ParametriseByChordLength(points);
  PeriodicSmoother smoother(p.knots, p.period);
  const auto smooth = [&](double alpha, double& max_dev) {
    smoother.Factorize(alpha);
    const auto gx = smoother.Solve(p.xs, alpha);
    const auto gy = smoother.Solve(p.ys, alpha);
    std::vector<Vec2> out(n);
    max_dev = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      out[k] = {gx[k], gy[k]};
      max_dev = std::max(max_dev, Distance(out[k], points[k]));
    }
    return out;
  };
  // Deviation grows monotonically with alpha: bisect log10(alpha) over [-6, 8].
  double lo = -6.0, hi = 8.0, dev = 0.0;
  std::vector<Vec2> best(points.begin(), points.end());
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    auto candidate = smooth(std::pow(10.0, mid), dev);
    if (dev <= tolerance) {
      best = std::move(candidate);
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return best;
}

}  // namespace slipstream
