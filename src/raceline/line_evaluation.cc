#include "raceline/line_evaluation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geometry/angles.h"
#include "geometry/closed_curve.h"

namespace slipstream {

LineEvaluation EvaluateLine(const Track& track, std::span<const Vec2> points,
                            const SpeedProfileParams& params,
                            const LineEvaluationOptions& options) {
  LineEvaluation out;
  if (!std::isfinite(options.spacing) || options.spacing <= 0.0) {
    out.message = "spacing: must be a positive number of metres";
    return out;
  }
  if (!std::isfinite(options.edge_tolerance) || options.edge_tolerance < 0.0) {
    out.message = "edge_tolerance: must be >= 0 m";
    return out;
  }
  std::vector<Vec2> distinct;
  distinct.reserve(points.size());
  for (const Vec2& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      out.message = "the line has a non-finite coordinate";
      return out;
    }
    if (distinct.empty() || Norm(p - distinct.back()) > 1e-9) distinct.push_back(p);
  }
  if (distinct.size() > 1 && Norm(distinct.front() - distinct.back()) <= 1e-9) distinct.pop_back();
  if (distinct.size() < 3) {
    out.message =
        fmt::format("a closed line needs at least 3 distinct points, got {}", distinct.size());
    return out;
  }

  const ClosedCurve curve = ClosedCurve::FromPoints(distinct, {.knot_spacing = options.spacing});
  const std::size_t n = curve.NumKnots();
  out.length = curve.Length();
  out.s.resize(n);
  out.position.resize(n);
  out.heading.resize(n);
  out.curvature.resize(n);
  out.track_s.resize(n);
  out.track_d.resize(n);
  std::vector<double> height(n);
  out.min_edge_distance = 1e300;
  double hint = track.ToFrenet(curve.Position(0.0)).s;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = curve.KnotS(i);
    const CurvePoint c = curve.Evaluate(s);
    out.s[i] = s;
    out.position[i] = c.position;
    out.heading[i] = c.heading;
    out.curvature[i] = c.curvature;
    out.max_abs_curvature = std::max(out.max_abs_curvature, std::abs(c.curvature));
    const FrenetPoint f = track.ToFrenet(c.position, hint);
    hint = f.s;
    out.track_s[i] = f.s;
    out.track_d[i] = f.d;
    const double edge = std::min(track.WidthLeft(f.s) - f.d, track.WidthRight(f.s) + f.d);
    out.min_edge_distance = std::min(out.min_edge_distance, edge);
    if (edge < -options.edge_tolerance && out.status != LineEvaluationStatus::kLeavesTrack) {
      out.status = LineEvaluationStatus::kLeavesTrack;
      out.message = fmt::format(
          "the line leaves the track {:.2f} m beyond the {} limit at line s = {:.1f} m (track s = "
          "{:.1f} m, x = {:.2f}, y = {:.2f})",
          -edge, f.d > 0.0 ? "left" : "right", s, f.s, c.position.x, c.position.y);
    }
    height[i] = track.SurfaceHeight(f.s, f.d);
  }
  if (out.status == LineEvaluationStatus::kLeavesTrack) return out;
  // A lap of the line must be a lap of the track, in its direction.
  double progress = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    progress += PeriodicDifference(out.track_s[(i + 1) % n], out.track_s[i], track.Length());
  }
  if (std::abs(progress - track.Length()) > 0.05 * track.Length()) {
    out.message = fmt::format(
        "the line covers {:.0f} m of the track's {:.0f} m lap in the driving direction; it must "
        "go once round, the same way as the track",
        progress, track.Length());
    return out;
  }

  const double ds = curve.KnotSpacing();
  std::vector<LinePoint> line(n);
  out.banking.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    line[i].ds = ds;
    line[i].curvature = out.curvature[i];
    line[i].banking = out.banking[i] = track.Banking(out.track_s[i]);
    line[i].grade = (height[(i + 1) % n] - height[i]) / ds;
  }
  SpeedProfile profile = ComputeSpeedProfile(line, params, options.start);
  if (profile.status != SpeedProfileStatus::kOk) {
    out.status = profile.status == SpeedProfileStatus::kInfeasible
                     ? LineEvaluationStatus::kInfeasible
                     : LineEvaluationStatus::kInvalidLine;
    out.message = "speed profile: " + profile.message;
    return out;
  }
  out.speed = std::move(profile.speed);
  out.acceleration = std::move(profile.acceleration);
  out.lap_time = profile.lap_time;
  out.finish_speed = profile.finish_speed;
  out.start = options.start;
  out.status = LineEvaluationStatus::kOk;
  return out;
}

}  // namespace slipstream
