#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fuzz_invariants.h"
#include "track/track.h"
#include "track/track_builder.h"

namespace slipstream::fuzz {

/// Build options with about 100 knots on the polyline through `points` (1 m knots at most): the
/// fuzz targets explore BuildTrack's checks, not its resolution.
inline TrackBuildOptions CoarseBuild(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2& a = points[i];
    const Vec2& b = points[(i + 1) % points.size()];
    length += std::hypot(b.x - a.x, b.y - a.y);
  }
  TrackBuildOptions options;
  if (std::isfinite(length)) options.knot_spacing = std::max(1.0, length / 100.0);
  return options;
}

/// What every built track promises the simulator and the planners: a finite positive length, a
/// centerline that closes on itself, and finite, positive widths and finite banking and elevation
/// at every knot.
inline void RequireGoodTrack(const Track& track) {
  const double length = track.Length();
  Require(std::isfinite(length) && length > 0.0, "a built track's length is not finite and > 0");
  const Vec2 start = track.ToMap(0.0, 0.0);
  const Vec2 end = track.ToMap(length, 0.0);
  Require(std::hypot(start.x - end.x, start.y - end.y) < 1e-6 * (1.0 + length),
          "a built track's centerline does not close");
  const TrackProfile& p = track.profile();
  for (std::size_t k = 0; k < track.NumKnots(); ++k) {
    Require(std::isfinite(p.width_left[k]) && p.width_left[k] > 0.0 &&
                std::isfinite(p.width_right[k]) && p.width_right[k] > 0.0,
            "a built track has a width that is not finite and > 0 at knot " + std::to_string(k));
    Require(std::isfinite(p.banking[k]) && std::isfinite(p.elevation[k]),
            "a built track has a non-finite banking or elevation at knot " + std::to_string(k));
    const Vec2 knot = track.ToMap(track.KnotS(k), 0.0);
    Require(std::isfinite(knot.x) && std::isfinite(knot.y),
            "a built track has a non-finite centerline point at knot " + std::to_string(k));
  }
  // Crossings are bridges: two passes far apart along s, at a real angle, with a finite overlap.
  const TrackBuildOptions defaults;
  for (const TrackCrossing& c : track.crossings()) {
    Require(c.s_first >= 0.0 && c.s_first < c.s_second && c.s_second <= length,
            "a crossing's passes are not 0 <= s_first < s_second <= the lap");
    Require(std::min(c.s_second - c.s_first, length - (c.s_second - c.s_first)) >=
                defaults.min_crossing_separation,
            "a crossing's passes are closer along s than min_crossing_separation");
    Require(std::isfinite(c.radius) && c.radius > 0.0 && c.angle >= 0.0 && c.angle <= 1.5708,
            "a crossing has a non-finite radius or an angle outside [0, pi/2]");
    Require(!track.SamePass(c.s_first, c.s_second),
            "SamePass does not tell a crossing's passes apart");
  }
  const double tolerance = track.build_report().centerline_tolerance;
  Require(
      std::isfinite(tolerance) && tolerance >= 0.0 &&
          tolerance <= std::max(defaults.centerline_tolerance, defaults.max_centerline_tolerance),
      "a built track's centerline smoothing is outside the tolerances it may use");
}

}  // namespace slipstream::fuzz
