#include "geometry/periodic_spline.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "geometry/angles.h"
#include "geometry/cyclic_tridiagonal.h"

namespace slipstream {
namespace {}  // namespace

PeriodicSpline PeriodicSpline::Uniform(std::span<const double> values, double period) {
  SLIPSTREAM_DEMAND(values.size() >= 3, "PeriodicSpline: at least 3 knots");
  std::vector<double> knots(values.size());
  const double h = period / static_cast<double>(values.size());
  for (std::size_t k = 0; k < knots.size(); ++k) knots[k] = static_cast<double>(k) * h;
  PeriodicSpline spline = FromKnots(knots, values, period);
  spline.uniform_spacing_ = h;
  return spline;
}

PeriodicSpline PeriodicSpline::FromKnots(std::span<const double> knots,
                                         std::span<const double> values, double period) {
  const std::size_t n = knots.size();
  SLIPSTREAM_DEMAND(n >= 3 && values.size() == n,
                    "PeriodicSpline: at least 3 knots, one value each");
  SLIPSTREAM_DEMAND(period > 0.0 && knots[0] == 0.0 && knots[n - 1] < period,
                    "PeriodicSpline: knots in [0, period)");

  std::vector<double> h(n);
  for (std::size_t k = 0; k < n; ++k) {
    h[k] = (k + 1 < n ? knots[k + 1] : period) - knots[k];
    SLIPSTREAM_DEMAND(h[k] > 0.0, "PeriodicSpline: strictly increasing knots");
  }

  // Second derivatives M_k from continuity of f' at every knot (de Boor, A Practical Guide to
  // Splines, ch. IV): h_{k-1} M_{k-1} + 2 (h_{k-1} + h_k) M_k + h_k M_{k+1} = 6 (Δ_k - Δ_{k-1}),
  // Δ_k = (y_{k+1} - y_k) / h_k, all indices cyclic.
  std::vector<double> lower(n), diag(n), upper(n), rhs(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t prev = (k + n - 1) % n;
    const std::size_t next = (k + 1) % n;
    lower[k] = h[prev];
    diag[k] = 2.0 * (h[prev] + h[k]);
    upper[k] = h[k];
    rhs[k] = 6.0 * ((values[next] - values[k]) / h[k] - (values[k] - values[prev]) / h[prev]);
  }
  const std::vector<double> m = SolveCyclicTridiagonal(lower, diag, upper, rhs);

  PeriodicSpline spline;
  spline.period_ = period;
  spline.knots_.assign(knots.begin(), knots.end());
  spline.segments_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = (k + 1) % n;
    Segment& seg = spline.segments_[k];
    seg.a = values[k];
    seg.b = (values[next] - values[k]) / h[k] - h[k] * (2.0 * m[k] + m[next]) / 6.0;
    seg.c = 0.5 * m[k];
    seg.d = (m[next] - m[k]) / (6.0 * h[k]);
  }
  return spline;
}

std::size_t PeriodicSpline::SegmentIndex(double t) const {
  return SegmentOfWrapped(WrapPeriodic(t, period_));
}

std::size_t PeriodicSpline::SegmentOfWrapped(double wrapped) const {
  const std::size_t n = knots_.size();
  if (uniform_spacing_ > 0.0) {
    return std::min(static_cast<std::size_t>(wrapped / uniform_spacing_), n - 1);
  }
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), wrapped);
  return static_cast<std::size_t>(it - knots_.begin()) - 1;
}

SplineSample PeriodicSpline::Evaluate(double t) const {
  const double wrapped = WrapPeriodic(t, period_);
  const std::size_t k = SegmentOfWrapped(wrapped);
  const Segment& seg = segments_[k];
  const double u = wrapped - knots_[k];
  return {seg.a + u * (seg.b + u * (seg.c + u * seg.d)),
          seg.b + u * (2.0 * seg.c + 3.0 * u * seg.d), 2.0 * seg.c + 6.0 * u * seg.d};
}

}  // namespace slipstream
