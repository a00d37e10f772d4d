#include "raceline/shifted_line.h"

#include <algorithm>
#include <cmath>

#include "geometry/closed_curve.h"

namespace slipstream {

ShiftReference MakeShiftReference(const Track& track, std::span<const double> s) {
  ShiftReference ref;
  ref.s.assign(s.begin(), s.end());
  ref.position.resize(s.size());
  ref.normal.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    ref.position[i] = track.ToMap(s[i], 0.0);
    const Vec2 t = track.Tangent(s[i]);
    ref.normal[i] = {-t.y, t.x};
  }
  return ref;
}

std::vector<Vec2> ShiftedPoints(const ShiftReference& ref, std::span<const double> alpha) {
  std::vector<Vec2> points(ref.position.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = ref.position[i] + alpha[i] * ref.normal[i];
  }
  return points;
}

ShiftedCurvature CurvatureAt(const ShiftReference& ref, std::span<const double> alpha,
                             std::size_t i) {
  const std::size_t n = ref.position.size();
  const std::size_t ip = (i + n - 1) % n, in = (i + 1) % n;
  const Vec2 a = ref.position[ip] + alpha[ip] * ref.normal[ip];
  const Vec2 b = ref.position[i] + alpha[i] * ref.normal[i];
  const Vec2 c = ref.position[in] + alpha[in] * ref.normal[in];
  const Vec2 d1 = 0.5 * (c - a);
  const Vec2 d2 = c - 2.0 * b + a;
  const double speed = Norm(d1);
  const double speed3 = speed * speed * speed;
  ShiftedCurvature k;
  k.value = Cross(d1, d2) / speed3;
  // dκ = (d(d1 × d2) − 3 κ |d1| (d1 · d d1)) / |d1|³ for each shift's d d1, d d2.
  const auto derivative = [&](const Vec2& dd1, const Vec2& dd2) {
    return (Cross(dd1, d2) + Cross(d1, dd2) - 3.0 * k.value * speed * Dot(d1, dd1)) / speed3;
  };
  k.d_prev = derivative(-0.5 * ref.normal[ip], ref.normal[ip]);
  k.d_this = derivative(Vec2{0.0, 0.0}, -2.0 * ref.normal[i]);
  k.d_next = derivative(0.5 * ref.normal[in], ref.normal[in]);
  return k;
}

bool TightenBoundsToSpline(const Track& track, const ShiftReference& ref,
                           std::span<const double> alpha, double keep_out, double step,
                           std::span<double> lower, std::span<double> upper) {
  const std::size_t n = ref.position.size();
  const double length = track.Length();
  const ClosedCurve line = ClosedCurve::FromPoints(ShiftedPoints(ref, alpha),
                                                   {.knot_spacing = std::max(0.25, 0.25 * step)});
  bool tightened = false;
  double hint = 0.0;
  for (std::size_t k = 0; k < line.NumKnots(); ++k) {
    const FrenetPoint f = k == 0 ? track.ToFrenet(line.Position(0.0))
                                 : track.ToFrenet(line.Position(line.KnotS(k)), hint);
    hint = f.s;
    const double excess_left = keep_out - (track.LaneWidthLeft(f.s) - f.d);
    const double excess_right = keep_out - (track.LaneWidthRight(f.s) + f.d);
    if (excess_left <= 1e-3 && excess_right <= 1e-3) continue;
    const auto i = static_cast<std::size_t>(std::lround(f.s / length * static_cast<double>(n))) % n;
    if (excess_left > 1e-3) {
      upper[i] = std::max(lower[i], upper[i] - excess_left - 1e-3);
    } else {
      lower[i] = std::min(upper[i], lower[i] + excess_right + 1e-3);
    }
    tightened = true;
  }
  return tightened;
}

}  // namespace slipstream
