#include "geometry/closed_curve.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/check.h"
#include "geometry/polyline.h"

namespace slipstream {
namespace {

// 5-point Gauss–Legendre nodes and weights on [-1, 1]: exact for polynomials up to degree 9, so the
// arc length of a cubic segment (a smooth integrand) is accurate to ~1e-12 at metre-scale knots.
constexpr std::array<double, 5> kGaussNodes = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                               0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeights = {0.2369268850561891, 0.4786286704993665,
                                                 0.5688888888888889, 0.4786286704993665,
                                                 0.2369268850561891};

double Speed(const PeriodicSpline& x, const PeriodicSpline& y, double t) {
  return std::hypot(x.Evaluate(t).d1, y.Evaluate(t).d1);
}

double ArcLength(const PeriodicSpline& x, const PeriodicSpline& y, double t0, double t1) {
  const double half = 0.5 * (t1 - t0);
  const double mid = 0.5 * (t1 + t0);
  double sum = 0.0;
  for (std::size_t i = 0; i < kGaussNodes.size(); ++i) {
    sum += kGaussWeights[i] * Speed(x, y, mid + half * kGaussNodes[i]);
  }
  return half * sum;
}

}  // namespace

ClosedCurve ClosedCurve::FromPoints(std::span<const Vec2> points,
                                    const ClosedCurveOptions& options) {
  std::vector<Vec2> distinct;
  distinct.reserve(points.size());
  for (const Vec2& p : points) {
    if (distinct.empty() || Distance(p, distinct.back()) > 1e-9) distinct.push_back(p);
  }
  while (distinct.size() > 1 && Distance(distinct.front(), distinct.back()) <= 1e-9) {
    distinct.pop_back();
  }
  SLIPSTREAM_DEMAND(distinct.size() >= 3 && options.knot_spacing > 0.0,
                    "ClosedCurve: needs >= 3 distinct points and knot_spacing > 0 (got {}, {})",
                    distinct.size(), options.knot_spacing);

  // Pass 1: chord-length parametrised interpolant through the input points.
  const std::size_t n = distinct.size();
  const ChordParametrisation param = ParametriseByChordLength(distinct);
  const std::vector<double>& chord_knots = param.knots;
  const double chord = param.period;
  const PeriodicSpline x0 = PeriodicSpline::FromKnots(chord_knots, param.xs, chord);
  const PeriodicSpline y0 = PeriodicSpline::FromKnots(chord_knots, param.ys, chord);

  std::vector<double> segment_start_s(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double t1 = k + 1 < n ? chord_knots[k + 1] : chord;
    segment_start_s[k + 1] = segment_start_s[k] + ArcLength(x0, y0, chord_knots[k], t1);
  }
  const double length = segment_start_s[n];

  // Pass 2: uniform arc-length knots, found by inverting s(t) per segment with Newton's method
  // (ds/dt = speed > 0, so it converges monotonically from the segment start).
  const auto num_knots =
      static_cast<std::size_t>(std::max(3.0, std::round(length / options.knot_spacing)));
  const double h = length / static_cast<double>(num_knots);
  std::vector<double> xu(num_knots), yu(num_knots);
  std::size_t seg = 0;
  for (std::size_t j = 0; j < num_knots; ++j) {
    const double target = static_cast<double>(j) * h;
    while (seg + 1 < n && segment_start_s[seg + 1] <= target) ++seg;
    const double t_start = chord_knots[seg];
    const double t_end = seg + 1 < n ? chord_knots[seg + 1] : chord;
    const double remaining = target - segment_start_s[seg];
    double t =
        t_start + remaining / (segment_start_s[seg + 1] - segment_start_s[seg]) * (t_end - t_start);
    for (int it = 0; it < 20; ++it) {
      const double step = (ArcLength(x0, y0, t_start, t) - remaining) / Speed(x0, y0, t);
      t -= step;
      if (std::abs(step) < 1e-12 * (1.0 + std::abs(t))) break;
    }
    xu[j] = x0.Value(t);
    yu[j] = y0.Value(t);
  }

  ClosedCurve curve;
  curve.x_ = PeriodicSpline::Uniform(xu, length);
  curve.y_ = PeriodicSpline::Uniform(yu, length);
  curve.length_ = length;
  return curve;
}

CurvePoint ClosedCurve::Evaluate(double s) const {
  const SplineSample sx = x_.Evaluate(s);
  const SplineSample sy = y_.Evaluate(s);
  CurvePoint p;
  p.position = {sx.value, sy.value};
  p.d1 = {sx.d1, sy.d1};
  p.d2 = {sx.d2, sy.d2};
  p.heading = std::atan2(sy.d1, sx.d1);
  const double speed = Norm(p.d1);
  p.curvature = Cross(p.d1, p.d2) / (speed * speed * speed);
  return p;
}

Vec2 ClosedCurve::Position(double s) const { return {x_.Value(s), y_.Value(s)}; }

void ClosedCurve::Derivatives(double s, Vec2& position, Vec2& d1, Vec2& d2) const {
  const SplineSample sx = x_.Evaluate(s);
  const SplineSample sy = y_.Evaluate(s);
  position = {sx.value, sy.value};
  d1 = {sx.d1, sy.d1};
  d2 = {sx.d2, sy.d2};
}

}  // namespace slipstream
