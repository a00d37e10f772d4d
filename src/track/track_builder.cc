#include "track/track_builder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/input_error.h"
#include "common/statistics.h"
#include "geometry/angles.h"
#include "geometry/polyline.h"
#include "geometry/smoothing_spline.h"

namespace slipstream {
namespace {

[[noreturn]] void Fail(const std::string& name, const std::string& what) {
  throw InputError(fmt::format("{}: {}", name, what));
}

// The longest circuit slipstream builds, m: the Nordschleife with the GP circuit is 25.4 km; a
// track ten times longer is a file in other units (mm, feet x 1000) or a broken one, and would
// need millions of knots.
constexpr double kMaxTrackLength = 200e3;
constexpr double kMaxKnots = 1e6;

// A track of the size the builder can hold, before anything is allocated for its knots.
void CheckSize(const std::string& name, const std::vector<Vec2>& points,
               const TrackBuildOptions& options) {
  double length = Distance(points.back(), points.front());
  for (std::size_t i = 0; i + 1 < points.size(); ++i) length += Distance(points[i], points[i + 1]);
  if (!(length <= kMaxTrackLength)) {
    Fail(name, fmt::format("the centerline is {:.0f} km long; a circuit is at most {:.0f} km (are "
                           "the coordinates in metres?)",
                           length / 1e3, kMaxTrackLength / 1e3));
  }
  if (!(length / options.knot_spacing <= kMaxKnots)) {
    Fail(name, fmt::format("knot_spacing {} m gives over {:.0f} knots on {:.1f} km",
                           options.knot_spacing, kMaxKnots, length / 1e3));
  }
}

// The largest change of direction between consecutive centerline segments: a hairpin of 10 m radius
// sampled every 17 m turns by 116 deg; beyond 150 deg the line folds back on itself.
constexpr double kMaxTurnDeg = 150.0;

// Cumulative arc length of a closed polyline at each point, and its total length.
std::pair<std::vector<double>, double> ArcLengths(const std::vector<Vec2>& points) {
  std::vector<double> s(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
    s[i] = s[i - 1] + Distance(points[i - 1], points[i]);
  return {s, s.back() + Distance(points.back(), points.front())};
}

void CheckClosedAndSimple(const std::string& name, const std::vector<Vec2>& points,
                          const std::vector<int>& lines, const TrackBuildOptions& options) {
  const auto line = [&](std::size_t i) {
    return lines.empty() ? fmt::format("point {}", i + 1) : fmt::format("line {}", lines[i]);
  };
  if (points.size() < 4) {
    Fail(name, fmt::format("{} centerline points; a closed track needs at least 4", points.size()));
  }
  std::vector<double> spacing(points.size() - 1);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    spacing[i] = Distance(points[i], points[i + 1]);
  }
  const double median = Median(spacing);
  const double gap = Distance(points.back(), points.front());
  if (gap > 4.0 * median && gap > 1.0) {
    Fail(name,
         fmt::format("centerline is not closed: its last point ({}) is {:.1f} m from its first, "
                     "{:.0f}x the median spacing of {:.2f} m",
                     line(points.size() - 1), gap, gap / median, median));
  }
  // Where the polyline reverses, the smoothing spline through it has a cusp: its tangent vanishes,
  // and Frenet coordinates near it are undefined (the fuzzer's back-and-forth line). The points
  // are distinct here (BuildTrack drops repeats).
  const std::size_t m = points.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 in = points[i] - points[(i + m - 1) % m];
    const Vec2 out = points[(i + 1) % m] - points[i];
    const double turn_deg = RadToDeg(std::atan2(std::abs(Cross(in, out)), Dot(in, out)));
    if (turn_deg > kMaxTurnDeg) {
      Fail(name, fmt::format("the centerline turns back by {:.0f} deg at {}: a circuit turns by at "
                             "most {:.0f} deg from one point to the next (sample a hairpin more "
                             "finely)",
                             turn_deg, line(i), kMaxTurnDeg));
    }
  }
  const auto [arc, length] = ArcLengths(points);
  for (const SegmentCrossing& c : FindSelfIntersections(points)) {
    const double apart =
        std::min(arc[c.second] - arc[c.first], length - (arc[c.second] - arc[c.first]));
    if (apart < options.min_crossing_separation) {
      Fail(name, fmt::format("centerline crosses itself near ({:.2f}, {:.2f}), between {} and {}, "
                             "{:.1f} m apart along it: a loop that folds back (a circuit may cross "
                             "itself only where its passes are at least {:.0f} m apart, a bridge)",
                             c.point.x, c.point.y, line(c.first), line(c.second), apart,
                             options.min_crossing_separation));
    }
  }
}

// The crossings of the smoothed centerline (its knot polyline), each with the extent of the
// overlap of the two roads (TrackCrossing::radius).
std::vector<TrackCrossing> FindTrackCrossings(const std::string& name, const FrenetFrame& frame,
                                              const TrackProfile& profile,
                                              const TrackBuildOptions& options) {
  const ClosedCurve& curve = frame.curve();
  const std::size_t n = curve.NumKnots();
  std::vector<Vec2> knots(n);
  for (std::size_t k = 0; k < n; ++k) knots[k] = curve.Position(curve.KnotS(k));
  std::vector<TrackCrossing> crossings;
  const double spacing = frame.Length() / static_cast<double>(n);
  for (const SegmentCrossing& c : FindSelfIntersections(knots)) {
    TrackCrossing crossing;
    // The crossing point's arc length on segment k, by projection onto it: clamped to the segment,
    // so rounding in the point (nearly parallel passes) cannot move s outside [0, length].
    const auto along = [&](std::size_t k) {
      const Vec2 segment = knots[(k + 1) % n] - knots[k];
      const double squared = Dot(segment, segment);
      const double t =
          squared > 0.0 ? std::clamp(Dot(c.point - knots[k], segment) / squared, 0.0, 1.0) : 0.0;
      return std::min(curve.KnotS(k) + t * spacing, frame.Length());
    };
    crossing.s_first = along(c.first);
    crossing.s_second = along(c.second);
    crossing.point = c.point;
    const double apart =
        std::abs(PeriodicDifference(crossing.s_second, crossing.s_first, frame.Length()));
    if (apart < options.min_crossing_separation) {
      Fail(name,
           fmt::format("the smoothed centerline crosses itself near ({:.2f}, {:.2f}) at s = {:.1f} "
                       "and {:.1f} m, {:.1f} m apart along it: a loop that folds back (a "
                       "circuit may cross itself only where its passes are at least {:.0f} m "
                       "apart, a bridge)",
                       c.point.x, c.point.y, crossing.s_first, crossing.s_second, apart,
                       options.min_crossing_separation));
    }
    const Vec2 t1 = curve.Evaluate(crossing.s_first).d1, t2 = curve.Evaluate(crossing.s_second).d1;
    const double sin_angle = std::abs(Cross(t1, t2)) / (Norm(t1) * Norm(t2));
    crossing.angle = std::asin(std::clamp(sin_angle, 0.0, 1.0));
    const auto width = [&](std::size_t k) {
      return profile.width_left[k] + profile.width_right[k];
    };
    // Passes that meet at a grazing angle overlap over a long stretch: bounded at 1/sin 10°.
    crossing.radius =
        (width(c.first) + width(c.second)) / (2.0 * std::max(sin_angle, std::sin(DegToRad(10.0)))) +
        10.0;
    crossings.push_back(crossing);
  }
  return crossings;
}

// Frenet coordinates of each input point on the centerline, s increasing from the first one's.
std::vector<FrenetPoint> FrenetOfPoints(const FrenetFrame& frame, const std::vector<Vec2>& points) {
  std::vector<FrenetPoint> out(points.size());
  out[0] = frame.ToFrenet(points[0]);
  double previous = out[0].s;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const FrenetPoint local = frame.ToFrenet(points[i], previous);
    previous += WrapPeriodic(local.s - previous, frame.Length());
    out[i] = {previous, local.d};
  }
  return out;
}

// Linear interpolation of per-point values at the knots, periodic in s.
std::vector<double> ResampleAtKnots(const FrenetFrame& frame, const std::vector<double>& point_s,
                                    const std::vector<double>& values) {
  const std::size_t n = frame.curve().NumKnots();
  const std::size_t m = values.size();
  const double length = frame.Length();
  std::vector<double> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    // Unwrapped into [point_s[0], point_s[0] + L), then the bracketing points point_s[j] <= s.
    double s = frame.curve().KnotS(k);
    if (s < point_s[0]) s += length;
    const auto j = static_cast<std::size_t>(std::upper_bound(point_s.begin(), point_s.end(), s) -
                                            point_s.begin() - 1);
    const double s0 = point_s[j];
    const double s1 = j + 1 < m ? point_s[j + 1] : point_s[0] + length;
    const double v1 = j + 1 < m ? values[j + 1] : values[0];
    const double t = s1 > s0 ? std::clamp((s - s0) / (s1 - s0), 0.0, 1.0) : 0.0;
    out[k] = values[j] * (1.0 - t) + v1 * t;
  }
  return out;
}

// Knot ranges [first, last] (cyclic) of apron stretches: runs wider than ratio × the median total
// width, extended to where the width stops falling on either side so the ramps belong to them.
std::vector<std::pair<std::size_t, std::size_t>> FindApronStretches(const TrackProfile& profile,
                                                                    double ratio) {
  std::vector<std::pair<std::size_t, std::size_t>> stretches;
  const std::size_t n = profile.width_left.size();
  if (ratio <= 0.0) return stretches;
  std::vector<double> total(n);
  for (std::size_t k = 0; k < n; ++k) total[k] = profile.width_left[k] + profile.width_right[k];
  const double threshold = ratio * Median(total);
  std::vector<bool> apron(n);
  for (std::size_t k = 0; k < n; ++k) apron[k] = total[k] > threshold;
  if (std::all_of(apron.begin(), apron.end(), [](bool a) { return a; })) return stretches;
  // Start the scan at a knot outside any apron so that stretches never wrap around the scan.
  std::size_t start = 0;
  while (apron[start]) ++start;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = (start + i) % n;
    if (!apron[k] || apron[(k + n - 1) % n]) continue;
    std::size_t first = k;
    std::size_t last = k;
    while (apron[(last + 1) % n]) last = (last + 1) % n;
    while (total[(first + n - 1) % n] < total[first]) first = (first + n - 1) % n;
    while (total[(last + 1) % n] < total[last]) last = (last + 1) % n;
    // A margin beyond the ramps, where a smoothed midline of the limits may still lean toward the
    // apron (by up to centerline_tolerance).
    constexpr std::size_t kMarginKnots = 20;
    if ((last + n - first) % n + 2 * kMarginKnots < n / 2) {
      first = (first + n - kMarginKnots) % n;
      last = (last + kMarginKnots) % n;
    }
    stretches.emplace_back(first, last);
  }
  return stretches;
}

std::size_t Span(const std::pair<std::size_t, std::size_t>& stretch, std::size_t n) {
  return (stretch.second + n - stretch.first) % n;
}

// The lane corridor: the limits, except across apron stretches, where both sides keep the widths of
// the stretch's ends, interpolated linearly in s (never wider than the limits).
void FillLaneCorridor(TrackProfile& profile, double apron_width_ratio) {
  const std::size_t n = profile.width_left.size();
  profile.lane_width_left = profile.width_left;
  profile.lane_width_right = profile.width_right;
  for (const auto& stretch : FindApronStretches(profile, apron_width_ratio)) {
    const std::size_t span = Span(stretch, n);
    for (auto* side : {&profile.lane_width_left, &profile.lane_width_right}) {
      const double w0 = (*side)[stretch.first];
      const double w1 = (*side)[stretch.second];
      for (std::size_t j = 1; j < span; ++j) {
        const std::size_t idx = (stretch.first + j) % n;
        const double t = static_cast<double>(j) / static_cast<double>(span);
        (*side)[idx] = std::min((*side)[idx], w0 * (1.0 - t) + w1 * t);
      }
    }
  }
}

// Centre points of the lane corridor: the first pass's centerline, and across each apron stretch a
// cubic Hermite curve between the midpoints at its ends, tangent to the centerline there — the
// racing surface continues smoothly where the map's lanelet spreads over the apron.
std::vector<Vec2> CorridorCenter(
    const FrenetFrame& frame, const TrackProfile& profile,
    const std::vector<std::pair<std::size_t, std::size_t>>& stretches) {
  const std::size_t n = frame.curve().NumKnots();
  std::vector<Vec2> center(n);
  // Outside the stretches the first pass's centerline stays: it is already the smoothed midline
  // (re-centring on widths measured to the map's chords would bring their corners back).
  for (std::size_t k = 0; k < n; ++k) center[k] = frame.ToMap(frame.curve().KnotS(k), 0.0);
  for (const auto& stretch : stretches) {
    const std::size_t span = Span(stretch, n);
    // The true midpoints of the limits at the stretch's ends.
    const auto midpoint = [&](std::size_t k) {
      return frame.ToMap(frame.curve().KnotS(k),
                         0.5 * (profile.width_left[k] - profile.width_right[k]));
    };
    const Vec2 p0 = midpoint(stretch.first);
    const Vec2 p1 = midpoint(stretch.second);
    const double chord = Distance(p0, p1);
    const CurvePoint c0 = frame.curve().Evaluate(frame.curve().KnotS(stretch.first));
    const CurvePoint c1 = frame.curve().Evaluate(frame.curve().KnotS(stretch.second));
    const Vec2 m0 = c0.d1 / Norm(c0.d1) * chord;
    const Vec2 m1 = c1.d1 / Norm(c1.d1) * chord;
    for (std::size_t j = 1; j < span; ++j) {
      const double t = static_cast<double>(j) / static_cast<double>(span);
      const double t2 = t * t, t3 = t2 * t;
      center[(stretch.first + j) % n] = p0 * (2 * t3 - 3 * t2 + 1) + m0 * (t3 - 2 * t2 + t) +
                                        p1 * (-2 * t3 + 3 * t2) + m1 * (t3 - t2);
    }
  }
  return center;
}

// Normals must not cross within the widths (a width beyond the local radius of curvature folds
// the boundary), and the two boundaries must neither cross themselves nor each other.
std::string CheckBoundaries(const Track& track) {
  const TrackProfile& profile = track.profile();
  for (std::size_t k = 0; k < track.NumKnots(); ++k) {
    const double s = track.KnotS(k);
    // The smoothed centerline may leave a narrow, sharply bent track (widths are measured from it):
    // a width <= 0 puts the car's reference line off the racing surface.
    if (!(profile.width_left[k] > 0.0 && profile.width_right[k] > 0.0)) {
      const Vec2 p = track.ToMap(s, 0.0);
      return fmt::format(
          "at s = {:.1f} m ({:.2f}, {:.2f}) the smoothed centerline is off the "
          "track: left width {:.2f} m, right {:.2f} m",
          s, p.x, p.y, profile.width_left[k], profile.width_right[k]);
    }
    const double kappa = track.Curvature(s);
    const double width = kappa > 0.0 ? profile.width_left[k] : profile.width_right[k];
    if (std::abs(kappa) * width >= 1.0) {
      return fmt::format(
          "normals cross at s = {:.1f} m ({:.2f}, {:.2f}): the {} width {:.2f} m exceeds the "
          "radius of curvature {:.2f} m",
          s, track.ToMap(s, 0.0).x, track.ToMap(s, 0.0).y, kappa > 0.0 ? "left" : "right", width,
          1.0 / std::abs(kappa));
    }
  }
  const std::vector<Vec2> left = track.LeftBoundary();
  const std::vector<Vec2> right = track.RightBoundary();
  // Boundary segment k runs from knot k to k + 1; at a crossing the edges of one pass cross those
  // of the other (four times), which is the bridge, not a fold.
  const auto at_bridge = [&](const SegmentCrossing& c) {
    return !track.SamePass(track.KnotS(c.first), track.KnotS(c.second));
  };
  const auto check = [&](const std::vector<SegmentCrossing>& crossings,
                         const char* what) -> std::string {
    for (const SegmentCrossing& c : crossings) {
      if (at_bridge(c)) continue;
      const FrenetPoint f = track.ToFrenet(c.point, track.KnotS(c.first));
      return fmt::format("{} near ({:.2f}, {:.2f}), s = {:.1f} m", what, c.point.x, c.point.y, f.s);
    }
    return {};
  };
  for (std::string error :
       {check(FindSelfIntersections(left), "left boundary crosses itself"),
        check(FindSelfIntersections(right), "right boundary crosses itself"),
        check(FindIntersections(left, right), "left and right boundaries cross")}) {
    if (!error.empty()) return error;
  }
  return {};
}

FrenetFrame MakeFrame(const std::vector<Vec2>& points, double max_width,
                      const TrackBuildOptions& options, double centerline_tolerance) {
  const std::vector<Vec2> smoothed = SmoothClosedPolyline(points, centerline_tolerance);
  ClosedCurve curve = ClosedCurve::FromPoints(smoothed, {.knot_spacing = options.knot_spacing});
  return FrenetFrame(std::move(curve), {.tube_radius = max_width + 1.0});
}

void CheckOptions(const std::string& name, const TrackBuildOptions& options) {
  if (!(options.knot_spacing > 0.0) || !std::isfinite(options.knot_spacing)) {
    Fail(name, fmt::format("knot_spacing must be > 0, got {}", options.knot_spacing));
  }
  if (!(options.centerline_tolerance >= 0.0) || !std::isfinite(options.centerline_tolerance)) {
    Fail(name,
         fmt::format("centerline_tolerance must be >= 0, got {}", options.centerline_tolerance));
  }
  if (!(options.surface_smoothing_length >= 0.0) ||
      !std::isfinite(options.surface_smoothing_length)) {
    Fail(name, fmt::format("surface_smoothing_length must be >= 0, got {}",
                           options.surface_smoothing_length));
  }
  if (!(options.max_centerline_tolerance >= 0.0) ||
      !std::isfinite(options.max_centerline_tolerance)) {
    Fail(name, fmt::format("max_centerline_tolerance must be >= 0, got {}",
                           options.max_centerline_tolerance));
  }
  if (!(options.min_crossing_separation >= 0.0) ||
      !std::isfinite(options.min_crossing_separation)) {
    Fail(name, fmt::format("min_crossing_separation must be >= 0, got {}",
                           options.min_crossing_separation));
  }
}

// TrackBuildOptions::surface_smoothing_length: the smoothing spline's alpha for its kernel
// half-width (Silverman 1984, eq. 1.3: lambda = (alpha / density)^(1/4), density = 1 / spacing).
void SmoothSurface(const FrenetFrame& frame, TrackProfile& profile,
                   const TrackBuildOptions& options) {
  if (options.surface_smoothing_length <= 0.0) return;
  const ClosedCurve& curve = frame.curve();
  std::vector<double> knots(curve.NumKnots());
  for (std::size_t k = 0; k < knots.size(); ++k) knots[k] = curve.KnotS(k);
  const double alpha = std::pow(options.surface_smoothing_length, 4) / options.knot_spacing;
  profile.elevation = SmoothPeriodic(knots, profile.elevation, curve.Length(), alpha);
  profile.banking = SmoothPeriodic(knots, profile.banking, curve.Length(), alpha);
}

// Distance t > 0 along the ray o + t dir to the nearest crossing with the closed polyline, searched
// in the index window [hint - back, hint + ahead]; updates hint to the hit segment.
std::optional<double> RayHit(const Vec2& o, const Vec2& dir, const std::vector<Vec3>& poly,
                             std::size_t& hint, double& z) {
  const std::size_t m = poly.size();
  const std::size_t back = std::min<std::size_t>(20, m);
  const std::size_t window = std::min<std::size_t>(back + 200, m);
  std::optional<double> best;
  std::size_t best_seg = hint;
  for (std::size_t w = 0; w < window; ++w) {
    const std::size_t i = (hint + m - back + w) % m;
    const Vec3& a3 = poly[i];
    const Vec3& b3 = poly[(i + 1) % m];
    const Vec2 a = a3.xy();
    const Vec2 e = b3.xy() - a;
    const double denom = Cross(dir, e);
    if (std::abs(denom) < 1e-12) continue;
    const Vec2 ao = a - o;
    const double t = Cross(ao, e) / denom;
    const double u = Cross(ao, dir) / denom;
    if (t > 0.0 && u >= 0.0 && u <= 1.0 && (!best || t < *best)) {
      best = t;
      best_seg = i;
      z = a3.z + u * (b3.z - a3.z);
    }
  }
  if (best) hint = best_seg;
  return best;
}

std::size_t NearestVertex(const Vec2& p, const std::vector<Vec3>& poly) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < poly.size(); ++i) {
    if (SquaredNorm(poly[i].xy() - p) < SquaredNorm(poly[best].xy() - p)) best = i;
  }
  return best;
}

// The centerline through `center` and the widths, banking and elevation measured along its
// normals to the two boundaries.
std::pair<FrenetFrame, TrackProfile> MeasureBounds(const std::string& name,
                                                   const BoundsSource& source,
                                                   const std::vector<Vec2>& center,
                                                   const TrackBuildOptions& options) {
  // A generous tube first; the measured widths set the real one below.
  FrenetFrame shape = MakeFrame(center, 1e3, options, options.centerline_tolerance);
  const std::size_t n = shape.curve().NumKnots();
  TrackProfile profile;
  profile.width_left.resize(n);
  profile.width_right.resize(n);
  profile.banking.resize(n);
  profile.elevation.resize(n);
  std::size_t hint_left = NearestVertex(shape.ToMap(0.0, 0.0), source.left);
  std::size_t hint_right = NearestVertex(shape.ToMap(0.0, 0.0), source.right);
  for (std::size_t k = 0; k < n; ++k) {
    const double s = shape.curve().KnotS(k);
    const CurvePoint c = shape.curve().Evaluate(s);
    const Vec2 normal = LeftNormal(c.d1 / Norm(c.d1));
    double z_left = 0.0;
    double z_right = 0.0;
    const auto w_left = RayHit(c.position, normal, source.left, hint_left, z_left);
    const auto w_right = RayHit(c.position, -normal, source.right, hint_right, z_right);
    if (!w_left || !w_right) {
      Fail(name,
           fmt::format("the normal at s = {:.1f} m ({:.2f}, {:.2f}) does not meet the {} boundary",
                       s, c.position.x, c.position.y, w_left ? "right" : "left"));
    }
    profile.width_left[k] = *w_left;
    profile.width_right[k] = *w_right;
    // z(d) = elevation + d tan(banking) through both boundary points (TrackProfile::banking).
    const double tan_bank = (z_left - z_right) / (*w_left + *w_right);
    profile.banking[k] = std::atan(tan_bank);
    profile.elevation[k] = z_left - *w_left * tan_bank;
  }
  return {std::move(shape), std::move(profile)};
}

}  // namespace

Track BuildTrack(const CenterlineSource& source, const TrackBuildOptions& options) {
  const std::string& name = source.name;
  CheckOptions(name, options);
  const std::size_t n = source.points.size();
  if (source.width_left.size() != n || source.width_right.size() != n ||
      (!source.banking.empty() && source.banking.size() != n) ||
      (!source.elevation.empty() && source.elevation.size() != n)) {
    Fail(name, "every centerline point needs a left and a right width");
  }
  const auto line = [&](std::size_t i) {
    return source.source_lines.empty() ? fmt::format("point {}", i + 1)
                                       : fmt::format("line {}", source.source_lines[i]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = IsFinite(source.points[i]) && std::isfinite(source.width_left[i]) &&
                        std::isfinite(source.width_right[i]) &&
                        (source.banking.empty() || std::isfinite(source.banking[i])) &&
                        (source.elevation.empty() || std::isfinite(source.elevation[i]));
    if (!finite) Fail(name, fmt::format("{}: values must be finite (no NaN or inf)", line(i)));
    if (source.width_left[i] <= 0.0 || source.width_right[i] <= 0.0) {
      Fail(name, fmt::format("{}: widths must be > 0, got right {} and left {}", line(i),
                             source.width_right[i], source.width_left[i]));
    }
    if (!source.banking.empty() && std::abs(source.banking[i]) >= kPi / 2) {
      Fail(name, fmt::format("{}: banking {} rad is not within (-pi/2, pi/2)", line(i),
                             source.banking[i]));
    }
  }

  // A point repeated in a row (or the first repeated as the last) carries no information, and a
  // zero-length segment would meet its neighbours' neighbours: a crossing 0 m long.
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i) {
    if (kept.empty() || Distance(source.points[i], source.points[kept.back()]) >= 1e-9) {
      kept.push_back(i);
    }
  }
  if (kept.size() > 1 && Distance(source.points[kept.back()], source.points[0]) < 1e-9) {
    kept.pop_back();
  }
  const std::size_t used = kept.size();
  const auto take = [&](const auto& v) {
    std::vector<typename std::decay_t<decltype(v)>::value_type> out(used);
    for (std::size_t k = 0; k < used; ++k) out[k] = v[kept[k]];
    return out;
  };
  const std::vector<Vec2> points = take(source.points);
  const std::vector<double> source_left = take(source.width_left);
  const std::vector<double> source_right = take(source.width_right);
  CheckClosedAndSimple(
      name, points, source.source_lines.empty() ? source.source_lines : take(source.source_lines),
      options);
  CheckSize(name, points, options);

  const double max_width =
      std::max(*std::max_element(source.width_left.begin(), source.width_left.end()),
               *std::max_element(source.width_right.begin(), source.width_right.end()));
  // One build at a smoothing tolerance: the track, or why its geometry is invalid.
  const auto build =
      [&](double tolerance,
          std::string raised_because) -> std::pair<std::optional<Track>, std::string> {
    FrenetFrame frame = MakeFrame(points, max_width, options, tolerance);
    // Keep the boundaries where the data put them although the smoothed centerline moved by d.
    const std::vector<FrenetPoint> frenet = FrenetOfPoints(frame, points);
    std::vector<double> point_s(used), width_left(used), width_right(used);
    for (std::size_t i = 0; i < used; ++i) {
      point_s[i] = frenet[i].s;
      width_left[i] = source_left[i] + frenet[i].d;
      width_right[i] = source_right[i] - frenet[i].d;
    }
    TrackProfile profile;
    profile.width_left = ResampleAtKnots(frame, point_s, width_left);
    profile.width_right = ResampleAtKnots(frame, point_s, width_right);
    profile.banking = source.banking.empty()
                          ? std::vector<double>(frame.curve().NumKnots(), 0.0)
                          : ResampleAtKnots(frame, point_s, take(source.banking));
    profile.elevation = source.elevation.empty()
                            ? std::vector<double>(frame.curve().NumKnots(), 0.0)
                            : ResampleAtKnots(frame, point_s, take(source.elevation));
    // TUM widths describe the racing surface itself: no apron to cut out.
    FillLaneCorridor(profile, 0.0);
    TrackBuildReport report;
    report.crossings = FindTrackCrossings(name, frame, profile, options);
    report.centerline_tolerance = tolerance;
    report.smoothing_raised_because = std::move(raised_because);
    Track track(name, std::move(frame), std::move(profile), std::move(report));
    std::string error = CheckBoundaries(track);
    if (!error.empty()) return {std::nullopt, std::move(error)};
    return {std::move(track), {}};
  };
  // TrackBuildOptions::max_centerline_tolerance: smooth more until the geometry is valid.
  double tolerance = options.centerline_tolerance;
  auto [track, error] = build(tolerance, "");
  while (!track && tolerance < options.max_centerline_tolerance) {
    std::string because = fmt::format("with {:.2f} m: {}", tolerance, error);
    tolerance = std::min(std::max(2.5 * tolerance, 0.1), options.max_centerline_tolerance);
    std::tie(track, error) = build(tolerance, std::move(because));
  }
  if (!track) {
    if (tolerance > options.centerline_tolerance) {
      error += fmt::format(" (with the centerline smoothed up to {:.2f} m)", tolerance);
    }
    Fail(name, error);
  }
  return std::move(*track);
}

Track BuildTrack(const BoundsSource& source, const TrackBuildOptions& options) {
  const std::string& name = source.name;
  CheckOptions(name, options);
  if (source.left.size() < 3 || source.right.size() < 3) {
    Fail(name, fmt::format("boundaries have {} (left) and {} (right) points; each needs at least 3",
                           source.left.size(), source.right.size()));
  }
  for (const auto* bound : {&source.left, &source.right}) {
    for (const Vec3& p : *bound) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        Fail(name, "boundary coordinates must be finite (no NaN or inf)");
      }
    }
  }
  CheckClosedAndSimple(name, source.center, {}, options);
  CheckSize(name, source.center, options);

  auto [shape, profile] = MeasureBounds(name, source, source.center, options);
  // Second pass: the centerline of the lane corridor, so that an apron does not pull it (and every
  // lane) off the racing surface.
  const auto stretches = FindApronStretches(profile, options.apron_width_ratio);
  if (!stretches.empty()) {
    std::tie(shape, profile) =
        MeasureBounds(name, source, CorridorCenter(shape, profile, stretches), options);
  }
  FillLaneCorridor(profile, options.apron_width_ratio);
  SmoothSurface(shape, profile, options);
  const double max_width =
      std::max(*std::max_element(profile.width_left.begin(), profile.width_left.end()),
               *std::max_element(profile.width_right.begin(), profile.width_right.end()));
  FrenetFrame frame(shape.curve(), {.tube_radius = max_width + 1.0});
  TrackBuildReport report;
  report.crossings = FindTrackCrossings(name, frame, profile, options);
  report.centerline_tolerance = options.centerline_tolerance;
  Track track(name, std::move(frame), std::move(profile), std::move(report));
  if (std::string error = CheckBoundaries(track); !error.empty()) Fail(name, error);
  return track;
}

}  // namespace slipstream
