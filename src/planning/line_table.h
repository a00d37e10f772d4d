#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "geometry/vec2.h"
#include "planning/race_lines.h"
#include "track/track.h"

namespace slipstream {

/// The planner's four lines (indexed by EgoLane) and the track under them, sampled at uniform
/// centreline arc length: what the predictive planner reads at every step of every candidate, so
/// that a lookup is an interpolation between two samples instead of a spline evaluation or a
/// nearest-point search. Each line is a function d(s) of the centreline s (a lane, and the
/// optimized line on an oval, cross each normal once), with its speed profile and curvature.
struct LineTable {
  double length = 0.0;                     ///< m, the lap
  double spacing = 1.0;                    ///< m of centreline between samples (length / samples)
  std::vector<Vec2> center;                ///< map frame
  std::vector<double> heading, curvature;  ///< the centreline's, rad and 1/m
  std::vector<double> width_left, width_right;        ///< m to the track limits
  std::vector<double> banking, grade;                 ///< rad (TUM's sign), dz/ds
  std::array<std::vector<double>, 4> d;               ///< m, each line's offset (left > 0)
  std::array<std::vector<double>, 4> speed;           ///< m/s, each line's planned speed
  std::array<std::vector<double>, 4> line_curvature;  ///< 1/m, each line's own
  std::array<double, 4> lap_time{};                   ///< s, of each line's profile
  SpeedProfileParams profile;  ///< RaceLines::profile: the limits a bent line is driven at
  double speed_scale = 1.0;

  std::size_t size() const { return center.size(); }

  /// Linear interpolation of a sampled quantity at centreline s (any real s: it wraps).
  double At(const std::vector<double>& values, double s) const;
  /// The centreline point and heading at s, interpolated.
  Vec2 CenterAt(double s) const;
  double HeadingAt(double s) const;
};

/// Samples `lines` over `track` every `spacing` metres of centreline (rounded so that the lap
/// holds a whole number of samples). Each line's offset and speed at a sample come from its two
/// path points whose centreline s bracket it.
LineTable BuildLineTable(const Track& track, const RaceLines& lines, double spacing = 1.0);

}  // namespace slipstream
