#include "track/lane.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/input_error.h"
#include "common/statistics.h"
#include "geometry/angles.h"
#include "geometry/uniform_samples.h"

namespace slipstream {

Lane Lane::AtOffset(const Track& track, const OffsetFunction& offset, std::string name,
                    const ClosedCurveOptions& options) {
  const std::size_t n = track.NumKnots();
  std::vector<Vec2> points(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double s = track.KnotS(k);
    const double d = offset(s);
    if (!std::isfinite(d))
      throw InputError(fmt::format("lane {}: offset at s = {:.1f} m is not finite", name, s));
    if (d > track.LaneWidthLeft(s) || -d > track.LaneWidthRight(s)) {
      throw InputError(
          fmt::format("lane {}: offset {:.2f} m at s = {:.1f} m leaves the lane corridor "
                      "[-{:.2f}, {:.2f}] m",
                      name, d, s, track.LaneWidthRight(s), track.LaneWidthLeft(s)));
    }
    if (1.0 - track.Curvature(s) * d <= 0.0) {
      throw InputError(
          fmt::format("lane {}: offset {:.2f} m at s = {:.1f} m is beyond the centre of "
                      "curvature; the lane would fold",
                      name, d, s));
    }
    points[k] = track.ToMap(s, d);
  }
  Lane lane;
  lane.name_ = std::move(name);
  lane.path_ = ClosedCurve::FromPoints(points, options);
  lane.track_length_ = track.Length();
  lane.offsets_.resize(n);
  for (std::size_t k = 0; k < n; ++k) lane.offsets_[k] = offset(track.KnotS(k));
  return lane;
}

Lane Lane::AtOffset(const Track& track, double offset, std::string name,
                    const ClosedCurveOptions& options) {
  return AtOffset(
      track, [offset](double) { return offset; }, std::move(name), options);
}

double Lane::OffsetAt(double s_track) const {
  return InterpolateUniformPeriodic(offsets_, track_length_, s_track);
}

std::vector<LanePoint> Lane::Sample(const Track& track, double spacing) const {
  const auto count = static_cast<std::size_t>(std::max(3.0, std::ceil(Length() / spacing)));
  std::vector<LanePoint> out(count);
  double s_hint = track.ToFrenet(path_.Position(0.0)).s;
  for (std::size_t i = 0; i < count; ++i) {
    const double s = std::min(static_cast<double>(i) * spacing, Length());
    const CurvePoint c = path_.Evaluate(s);
    const FrenetPoint f = track.ToFrenet(c.position, s_hint);
    s_hint = f.s;
    out[i] = {s, f.s, f.d, c.position, c.heading, c.curvature};
  }
  return out;
}

ThreeLaneOffsets WinningEntryLaneOffsets() { return {5.15, 1.2, -3.2}; }

ThreeLaneOffsets EquispacedLaneOffsets(const Track& track, double margin) {
  // Medians of the corridor's widths toward the inside and the outside.
  std::vector<double> inside, outside;
  for (std::size_t k = 0; k < track.NumKnots(); ++k) {
    const bool ccw = track.InsideSign() > 0.0;
    inside.push_back(ccw ? track.profile().lane_width_left[k]
                         : track.profile().lane_width_right[k]);
    outside.push_back(ccw ? track.profile().lane_width_right[k]
                          : track.profile().lane_width_left[k]);
  }
  const double hi = Median(inside) - margin;
  const double lo = -(Median(outside) - margin);
  const double third = (hi - lo) / 3.0;
  return {hi - 0.5 * third, lo + 1.5 * third, lo + 0.5 * third};
}

std::array<Lane, 3> MakeThreeLanes(const Track& track, const ThreeLaneOffsets& offsets) {
  const double sign = track.InsideSign();
  return {Lane::AtOffset(track, sign * offsets.outer, "outer"),
          Lane::AtOffset(track, sign * offsets.center, "center"),
          Lane::AtOffset(track, sign * offsets.inner, "inner")};
}

std::string ToString(LaneId lane) {
  switch (lane) {
    case LaneId::kOuter:
      return "outer";
    case LaneId::kCenter:
      return "center";
    case LaneId::kInner:
      return "inner";
  }
  return "?";
}

}  // namespace slipstream
