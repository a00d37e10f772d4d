#pragma once

#include <optional>
#include <vector>

#include "geometry/frenet_frame.h"
#include "geometry/vec2.h"

namespace slipstream {

/// A Frenet frame's curve sampled every `spacing` metres (position, unit tangent, curvature), for
/// projecting many points near a known s quickly: walk from the hint's sample to the one whose
/// normal line passes within half a spacing of the point, then read d off that sample's tangent
/// and s with the curvature's stretch, t / (1 − κ d). The error is the curve's bend over half a
/// spacing, κ (spacing/2)² / 2 — 0.5 mm in d for 1 m samples on a 250 m radius — against a
/// Newton projection's ~0.2 µs per point on the spline (FrenetFrame::ProjectLocal). For a LiDAR
/// scan's thousand points per 0.1 s.
class SampledFrenet {
 public:
  SampledFrenet() = default;
  explicit SampledFrenet(const FrenetFrame& frame, double spacing = 1.0);

  /// The Frenet point of `p_map` found from `s_hint` within `max_steps` samples, or none (the
  /// point is further along than that from the hint, or beyond a centre of curvature where the
  /// walk does not settle).
  std::optional<FrenetPoint> Project(const Vec2& p_map, double s_hint, int max_steps = 64) const;

  double Length() const { return length_; }

 private:
  double length_ = 0.0;
  double spacing_ = 1.0;
  std::vector<Vec2> position_;
  std::vector<Vec2> tangent_;
  std::vector<double> curvature_;
};

}  // namespace slipstream
