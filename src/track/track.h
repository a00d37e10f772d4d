#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "geometry/frenet_frame.h"
#include "geometry/periodic_spline.h"
#include "geometry/vec2.h"

namespace slipstream {

/// Everything a track knows along its centerline, sampled at the centerline's uniform knots
/// (knot k at s = k * Length() / n).
///
/// Two pairs of widths: the track limits (the drivable area; the competition's "area within the
/// lanelet", used for the track-limit penalty and collisions with the edge) and the lane corridor
/// (the racing surface that lanes are laid out on; equal to the limits except where a map includes
/// an apron or pit area, see track_builder.h).
struct TrackProfile {
  std::vector<double> width_left;        ///< m, centerline to the left limit
  std::vector<double> width_right;       ///< m, centerline to the right limit
  std::vector<double> lane_width_left;   ///< m, centerline to the left edge of the lane corridor
  std::vector<double> lane_width_right;  ///< m
  /// Road bank angle, rad: the roll of the road surface about the driving direction by the
  /// right-hand rule (x forward, y left, z up), so banking > 0 raises the left edge and the road
  /// height across the track is z(s, d) = elevation(s) + d tan(banking(s)). This is the convention
  /// of TUM's `banking_rad` column: a counter-clockwise oval such as IMS has banking < 0 in its
  /// turns.
  std::vector<double> banking;
  std::vector<double> elevation;  ///< m, of the centerline
};

/// Where a circuit crosses itself (Suzuka's crossover): a bridge, one pass over the other, each at
/// the height its own profile gives it. Found on the smoothed centerline when the track is built
/// (track_builder.h: the passes must be far apart along s, or it is a fold, not a bridge).
struct TrackCrossing {
  double s_first = 0.0;   ///< m, centerline s of the first pass at the crossing
  double s_second = 0.0;  ///< m, of the second pass (s_second > s_first)
  Vec2 point;             ///< map frame
  double angle = 0.0;     ///< rad in (0, π/2], between the two passes
  /// m: around `point` and within this distance along each pass's s, the two roads overlap in the
  /// map plane — half the diagonal of their overlap, (W₁ + W₂) / (2 sin angle), plus 10 m.
  double radius = 0.0;
};

/// How the builder made the track from its source, for `track info` and notes to the user.
struct TrackBuildReport {
  std::vector<TrackCrossing> crossings;
  /// m, how far the smoothed centerline was allowed to move from the given points.
  double centerline_tolerance = 0.0;
  /// Empty when the requested tolerance gave a valid track; else why it was raised (the check that
  /// failed at the last smaller tolerance, e.g. "normals cross at s = ...").
  std::string smoothing_raised_because;
};

/// Direction in which a closed track is driven.
enum class TrackDirection { kCounterClockwise, kClockwise };

/// A closed race track: an arc-length parametrised C2 centerline (its Frenet frame), widths,
/// banking and elevation as functions of s. Immutable after construction; cheap queries.
class Track {
 public:
  Track() = default;
  /// The profile's vectors must each have one value per centerline knot (checked, aborts).
  Track(std::string name, FrenetFrame frame, TrackProfile profile, TrackBuildReport report = {});

  const std::string& name() const { return name_; }
  const FrenetFrame& frame() const { return frame_; }
  const ClosedCurve& centerline() const { return frame_.curve(); }
  const TrackProfile& profile() const { return profile_; }
  double Length() const { return frame_.Length(); }
  std::size_t NumKnots() const { return frame_.curve().NumKnots(); }
  double KnotS(std::size_t k) const { return frame_.curve().KnotS(k); }
  /// The sign of the centerline's total turning; for a circuit that crosses itself (turning number
  /// 0, a figure eight) the sign of its enclosed signed area, i.e. the direction of its larger
  /// loop.
  TrackDirection Direction() const { return direction_; }
  /// +1 when the inside of the track is to the left (counter-clockwise), -1 otherwise.
  double InsideSign() const { return direction_ == TrackDirection::kCounterClockwise ? 1.0 : -1.0; }

  double WidthLeft(double s) const { return Linear(profile_.width_left, s); }
  double WidthRight(double s) const { return Linear(profile_.width_right, s); }
  double LaneWidthLeft(double s) const { return Linear(profile_.lane_width_left, s); }
  double LaneWidthRight(double s) const { return Linear(profile_.lane_width_right, s); }
  double Banking(double s) const { return banking_.Value(s); }
  double Elevation(double s) const { return elevation_.Value(s); }
  /// Road grade along the centerline, dz/ds (> 0 uphill in the driving direction).
  double Grade(double s) const { return elevation_.Evaluate(s).d1; }
  /// ENU heading of the centerline, rad.
  double Heading(double s) const { return frame_.curve().Evaluate(s).heading; }
  /// Unit tangent of the centerline (cos, sin of the heading), without the atan2.
  Vec2 Tangent(double s) const {
    Vec2 p, d1, d2;
    frame_.curve().Derivatives(s, p, d1, d2);
    return d1 / Norm(d1);
  }
  double Curvature(double s) const { return frame_.curve().Evaluate(s).curvature; }
  /// Height of the road surface at a Frenet point.
  double SurfaceHeight(double s, double d) const;

  FrenetPoint ToFrenet(const Vec2& p_map) const { return frame_.ToFrenet(p_map); }
  /// Hinted projection for something moving along the track: O(1) while the point stays on the
  /// track near the hint, the global search otherwise — except that near a crossing a point off
  /// the hinted pass stays on it rather than jumping to the other pass.
  FrenetPoint ToFrenet(const Vec2& p_map, double s_hint) const;

  /// Where the centerline crosses itself; empty for almost every circuit.
  const std::vector<TrackCrossing>& crossings() const { return report_.crossings; }
  const TrackBuildReport& build_report() const { return report_; }
  /// False when s_a and s_b are at one crossing on its two different passes (a car on the bridge
  /// and one under it); true otherwise, and always on a track that does not cross itself.
  bool SamePass(double s_a, double s_b) const;
  Vec2 ToMap(double s, double d) const { return frame_.ToMap(s, d); }

  /// Inside the track limits (boundary counts as inside).
  bool Contains(const FrenetPoint& p) const;
  bool Contains(const Vec2& p_map) const { return Contains(ToFrenet(p_map)); }
  bool Contains(const Vec2& p_map, double s_hint) const {
    return Contains(ToFrenet(p_map, s_hint));
  }
  /// All corners of a footprint inside the limits. The edges between corners are not tested: they
  /// can only cut the boundary where it is concave by more than a car's length allows, which the
  /// track's curvature limits rule out for car-sized footprints.
  bool ContainsFootprint(const std::array<Vec2, 4>& corners_map, double s_hint) const;

  /// The limits as closed polylines through the knots (for export, drawing, ray casting).
  std::vector<Vec2> LeftBoundary() const;
  std::vector<Vec2> RightBoundary() const;

 private:
  double Linear(const std::vector<double>& values, double s) const;

  std::string name_;
  FrenetFrame frame_;
  TrackProfile profile_;
  PeriodicSpline banking_;
  PeriodicSpline elevation_;
  TrackBuildReport report_;
  TrackDirection direction_ = TrackDirection::kCounterClockwise;
};

}  // namespace slipstream
