#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "geometry/closed_curve.h"
#include "track/track.h"

namespace slipstream {

/// One waypoint of a lane: where it is, where it points, how it bends.
struct LanePoint {
  double s_lane = 0.0;   ///< arc length along the lane, m
  double s_track = 0.0;  ///< arc length of the foot point on the track's centerline, m
  double d = 0.0;        ///< lateral offset from the centerline, m (> 0 left)
  Vec2 position;
  double heading = 0.0;    ///< ENU yaw, rad
  double curvature = 0.0;  ///< 1/m, > 0 turning left
};

/// A closed path at a lateral offset d(s) from a track's centerline, with its own arc length and
/// curvature: it is a ClosedCurve through the offset points, so its curvature is that of the path
/// actually driven (κ / (1 - κ d) for a constant offset), not the centerline's.
class Lane {
 public:
  using OffsetFunction = std::function<double(double s_track)>;

  /// Throws InputError when the offset leaves the lane corridor or folds the path (1 - κ d <= 0).
  static Lane AtOffset(const Track& track, const OffsetFunction& offset, std::string name,
                       const ClosedCurveOptions& options = {});
  static Lane AtOffset(const Track& track, double offset, std::string name,
                       const ClosedCurveOptions& options = {});

  const std::string& name() const { return name_; }
  const ClosedCurve& path() const { return path_; }
  double Length() const { return path_.Length(); }
  double Curvature(double s_lane) const { return path_.Evaluate(s_lane).curvature; }
  /// Offset from the centerline at a centerline arc length (linear between the lane's knots).
  double OffsetAt(double s_track) const;

  /// Waypoints every `spacing` metres of the lane (the last interval is shortened to close it),
  /// with their Frenet coordinates on `track` (the track the lane was made on).
  std::vector<LanePoint> Sample(const Track& track, double spacing) const;

 private:
  std::string name_;
  ClosedCurve path_;
  std::vector<double> offsets_;  // at the track's knots
  double track_length_ = 0.0;
};

/// The paper's three lanes and their numbering in the winning code (lane 3 is the optimized line).
enum class LaneId { kOuter = 0, kCenter = 1, kInner = 2 };

/// "outer", "center", "inner".
std::string ToString(LaneId lane);

/// Lateral offsets of the three lanes from the centerline, m, > 0 toward the inside of the track
/// (whichever side that is).
struct ThreeLaneOffsets {
  double inner = 5.15;
  double center = 1.2;
  double outer = -3.2;
};

/// The winning entry's offsets (winning-entry-notes.md: +3.2 m outer, -1.2 m center, -5.15 m inner
/// from the lanelet centerline, negative toward the inside), here with inside positive.
ThreeLaneOffsets WinningEntryLaneOffsets();
/// Three equal lanes across the lane corridor, `margin` m in from each edge: their centres, with
/// the offsets the corridor's median widths give.
ThreeLaneOffsets EquispacedLaneOffsets(const Track& track, double margin = 1.0);

/// Outer, center, inner lanes (indexed by LaneId) at constant offsets toward the inside.
std::array<Lane, 3> MakeThreeLanes(const Track& track, const ThreeLaneOffsets& offsets);

}  // namespace slipstream
