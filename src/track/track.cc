#include "track/track.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "geometry/angles.h"
#include "geometry/polyline.h"
#include "geometry/uniform_samples.h"

namespace slipstream {

Track::Track(std::string name, FrenetFrame frame, TrackProfile profile, TrackBuildReport report)
    : name_(std::move(name)),
      frame_(std::move(frame)),
      profile_(std::move(profile)),
      report_(std::move(report)) {
  const std::size_t n = frame_.curve().NumKnots();
  for (const auto* v : {&profile_.width_left, &profile_.width_right, &profile_.lane_width_left,
                        &profile_.lane_width_right, &profile_.banking, &profile_.elevation}) {
    SLIPSTREAM_DEMAND(v->size() == n, "Track: profile has {} values, centerline {} knots",
                      v->size(), n);
  }
  banking_ = PeriodicSpline::Uniform(profile_.banking, Length());
  elevation_ = PeriodicSpline::Uniform(profile_.elevation, Length());
  // Total turning of a simple closed curve is ±2π; its sign is the driving direction.
  double turning = 0.0;
  const double ds = Length() / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) turning += Curvature(KnotS(k)) * ds;
  if (std::abs(turning) < kPi) {
    // Turning number 0 (a figure eight): the larger loop decides.
    std::vector<Vec2> knots(n);
    for (std::size_t k = 0; k < n; ++k) knots[k] = ToMap(KnotS(k), 0.0);
    turning = SignedDoubleArea(knots);
  }
  direction_ = turning >= 0.0 ? TrackDirection::kCounterClockwise : TrackDirection::kClockwise;
}

double Track::Linear(const std::vector<double>& values, double s) const {
  return InterpolateUniformPeriodic(values, Length(), s);
}

double Track::SurfaceHeight(double s, double d) const {
  return Elevation(s) + d * std::tan(Banking(s));
}

FrenetPoint Track::ToFrenet(const Vec2& p_map, double s_hint) const {
  // Bounds of a valid track neither cross each other nor fold (track_builder checks both), so a
  // local foot point at which the point lies inside the limits is the global one.
  const FrenetFrame::LocalProjection local = frame_.ProjectLocal(p_map, s_hint);
  if (local.converged && Contains(local.point)) return local.point;
  const FrenetPoint global = frame_.ToFrenet(p_map);
  // Off the road beside a bridge, the nearest foot point may be the other pass's.
  if (local.converged && !SamePass(s_hint, global.s)) return local.point;
  return global;
}

bool Track::SamePass(double s_a, double s_b) const {
  for (const TrackCrossing& c : report_.crossings) {
    const auto near = [&](double s, double at) {
      return std::abs(PeriodicDifference(s, at, Length())) <= c.radius;
    };
    if ((near(s_a, c.s_first) && near(s_b, c.s_second)) ||
        (near(s_a, c.s_second) && near(s_b, c.s_first))) {
      return false;
    }
  }
  return true;
}

bool Track::Contains(const FrenetPoint& p) const {
  return p.d <= WidthLeft(p.s) && -p.d <= WidthRight(p.s);
}

bool Track::ContainsFootprint(const std::array<Vec2, 4>& corners_map, double s_hint) const {
  for (const Vec2& corner : corners_map) {
    if (!Contains(corner, s_hint)) return false;
  }
  return true;
}

std::vector<Vec2> Track::LeftBoundary() const {
  std::vector<Vec2> points(NumKnots());
  for (std::size_t k = 0; k < points.size(); ++k) {
    points[k] = ToMap(KnotS(k), profile_.width_left[k]);
  }
  return points;
}

std::vector<Vec2> Track::RightBoundary() const {
  std::vector<Vec2> points(NumKnots());
  for (std::size_t k = 0; k < points.size(); ++k) {
    points[k] = ToMap(KnotS(k), -profile_.width_right[k]);
  }
  return points;
}

}  // namespace slipstream
