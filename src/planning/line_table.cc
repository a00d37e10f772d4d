#include "planning/line_table.h"

#include <algorithm>
#include <cmath>

#include "geometry/angles.h"

namespace slipstream {
namespace {

// Splits a centreline s into the sample below it and the fraction to the next.
struct Bracket {
  std::size_t i = 0, j = 0;
  double u = 0.0;
};

Bracket BracketOf(const LineTable& t, double s) {
  const double x = WrapPeriodic(s, t.length) / t.spacing;
  const auto n = t.size();
  const auto i = std::min(static_cast<std::size_t>(x), n - 1);
  return {i, (i + 1) % n, x - static_cast<double>(i)};
}

}  // namespace

double LineTable::At(const std::vector<double>& values, double s) const {
  const Bracket b = BracketOf(*this, s);
  return values[b.i] + b.u * (values[b.j] - values[b.i]);
}

Vec2 LineTable::CenterAt(double s) const {
  const Bracket b = BracketOf(*this, s);
  return center[b.i] + b.u * (center[b.j] - center[b.i]);
}

double LineTable::HeadingAt(double s) const {
  const Bracket b = BracketOf(*this, s);
  return heading[b.i] + b.u * WrapAngle(heading[b.j] - heading[b.i]);
}

LineTable BuildLineTable(const Track& track, const RaceLines& lines, double spacing) {
  LineTable t;
  t.length = track.Length();
  t.profile = lines.profile;
  t.speed_scale = lines.speed_scale;
  const auto n = static_cast<std::size_t>(std::max(4.0, std::round(t.length / spacing)));
  t.spacing = t.length / static_cast<double>(n);
  t.center.resize(n);
  t.heading.resize(n);
  t.curvature.resize(n);
  t.width_left.resize(n);
  t.width_right.resize(n);
  t.banking.resize(n);
  t.grade.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double s = static_cast<double>(k) * t.spacing;
    t.center[k] = track.ToMap(s, 0.0);
    t.heading[k] = track.Heading(s);
    t.curvature[k] = track.Curvature(s);
    t.width_left[k] = track.WidthLeft(s);
    t.width_right[k] = track.WidthRight(s);
    t.banking[k] = track.Banking(s);
    t.grade[k] = track.Grade(s);
  }
  for (std::size_t line = 0; line < 4; ++line) {
    const LanePath& path = lines.paths[line];
    t.lap_time[line] = path.lap_time;
    // The path's points in order of centreline s (a path starts anywhere along the lap), then
    // each sample from the two points around it.
    const std::size_t m = path.points.size();
    std::vector<std::size_t> order(m);
    for (std::size_t i = 0; i < m; ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return path.track_s[a] < path.track_s[b]; });
    std::vector<double>& d = t.d[line];
    std::vector<double>& v = t.speed[line];
    std::vector<double>& kappa = t.line_curvature[line];
    d.resize(n);
    v.resize(n);
    kappa.resize(n);
    std::size_t r = 0;  // order[r] is the first point at or beyond the sample
    for (std::size_t k = 0; k < n; ++k) {
      const double s = static_cast<double>(k) * t.spacing;
      while (r < m && path.track_s[order[r]] < s) ++r;
      const std::size_t hi = order[r % m], lo = order[(r + m - 1) % m];
      const double s_lo = path.track_s[lo];
      double gap = PeriodicDifference(path.track_s[hi], s_lo, t.length);
      if (gap <= 0.0) gap = t.length;  // one point only
      const double u = std::clamp(PeriodicDifference(s, s_lo, t.length) / gap, 0.0, 1.0);
      const msgs::TrajectoryPoint &a = path.points[lo], &b = path.points[hi];
      d[k] = path.track_d[lo] + u * (path.track_d[hi] - path.track_d[lo]);
      v[k] = a.speed + u * (b.speed - a.speed);
      kappa[k] = a.curvature + u * (b.curvature - a.curvature);
    }
  }
  return t;
}

}  // namespace slipstream
