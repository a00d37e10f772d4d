#pragma once

#include <span>
#include <string>

namespace slipstream {

/// An obstacle point (a non-ground LiDAR return) relative to the path the ego follows: `ahead` is
/// its distance along the track from the ego (m, < 0 behind), `lateral` its offset from the path
/// at that place (m, > 0 to the left of the path, i.e. toward the track's left).
struct PathPoint {
  double ahead = 0.0;
  double lateral = 0.0;
};

/// A lateral shift of the followed lane away from a car that reaches into it.
///
/// The paper's lanes are 4.4 m apart (winning-entry-notes.md) and the NPCs do not keep to them: a
/// car between two lanes is within a car's width of both. The lane counts do not see it as
/// occupying either lane (a few points each), so the paper's stack neither switches nor passes: it
/// brakes behind a car it could pass with a metre to spare. The nudge moves the path sideways, as
/// little as possible, so that every obstacle point near it keeps `clearance` from the ego's
/// centre line, within the track limits and by no more than `max_offset` (more is a lane change,
/// which stays the lane selector's decision). Where no such shift exists the path stays on the side
/// it has taken (or on the line) and the gap keeping brakes, as before.
struct LateralNudgeParams {
  /// Off: the paper's stack (its lanes as they are). On in `--preset slipstream`.
  bool enabled = false;
  /// m from the shifted path to any obstacle point: half the car's width (0.96 m, the Dallara's
  /// 1.93 m) and a metre of margin for tracking error and the car's motion between scans.
  double clearance = 2.0;
  double range_ahead = 60.0;  ///< m: points further ahead do not shift the path yet
  /// m: points this far behind the ego still hold the shift (a car alongside is passed only when
  /// its tail is behind the ego's).
  double range_behind = 6.0;
  /// m: the largest shift; half the 4.4 m between lanes.
  double max_offset = 2.0;
  /// m/s: how fast the shift moves sideways (the path ramps to it over ego speed / this metres).
  double lateral_rate = 1.5;
  /// m/s: after a lane switch the new line's path starts at the car and ramps to the line at this
  /// rate (a 4.4 m lane change in 1.5 s); 0: the path steps to the new line (the paper's).
  double lane_change_rate = 3.0;
  /// The path is shifted only when at least this many points are within the clearance of it: a car
  /// 50 m ahead gives the competition LiDAR a handful, a stray return of the ground or the wall
  /// comes one or two at a time.
  int min_points = 3;
  /// m from the track limits to the ego's centre line: half the car's width and half a metre.
  double limit_margin = 1.5;
  /// m: the largest controller error beside the path taken to persist
  /// (NudgeInput::tracking_offset).
  double max_tracking_offset = 1.0;
  /// m: returns this close to the track limits (or beyond) are the wall, not a car.
  double edge_band = 0.5;
  /// m: with the nudge, a point this close to the shifted path (or to the ego's own line) is a car
  /// ahead for the gap keeping — the paper's 1.4 m lane radius (winning-entry-notes.md) — once
  /// min_points points are in that corridor.
  double lead_half_width = 1.4;
  /// m/s: the selected line is held up (LaneSelectorInput::held_up) while the speed the gap keeping
  /// allows behind the car in its corridor is this much under the line's speed profile.
  double held_up_margin = 1.0;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("enabled", enabled);
    a.Visit("clearance", clearance);
    a.Visit("range_ahead", range_ahead);
    a.Visit("range_behind", range_behind);
    a.Visit("max_offset", max_offset);
    a.Visit("lateral_rate", lateral_rate);
    a.Visit("lane_change_rate", lane_change_rate);
    a.Visit("min_points", min_points);
    a.Visit("limit_margin", limit_margin);
    a.Visit("max_tracking_offset", max_tracking_offset);
    a.Visit("edge_band", edge_band);
    a.Visit("lead_half_width", lead_half_width);
    a.Visit("held_up_margin", held_up_margin);
  }
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const LateralNudgeParams& params);

struct NudgeInput {
  std::span<const PathPoint> points;
  /// The room to the track limits at the ego, measured from the path (right < 0 < left, with the
  /// car's half width and a margin already taken off): the shift stays inside [right, left].
  double room_right = -2.0;
  double room_left = 2.0;
  /// The shift chosen for the previous scan: where both sides are free, its side is kept.
  double previous_offset = 0.0;
  /// m: where the car runs beside the path it is given (the controller's lateral error, > 0 to
  /// the left), taken to persist — a kinematic MPC runs a metre wide through the turns — so that
  /// the car, not the line, keeps the clearance and stays inside the room.
  double tracking_offset = 0.0;
};

enum class NudgeStatus {
  kClear,    ///< fewer than min_points points within the clearance of the path: no shift
  kShifted,  ///< shifted so that every point keeps the clearance
  /// No shift within the limits clears every point: the side already taken is kept, as far out as
  /// allowed (none if there was no shift); the gap keeping brakes.
  kNoRoom,
};

struct NudgeResult {
  NudgeStatus status = NudgeStatus::kClear;
  double offset = 0.0;      ///< m, > 0 to the left
  int points_in_range = 0;  ///< points within range_behind..range_ahead
};

/// With fewer than min_points points within the clearance of the car's path (the path shifted by
/// tracking_offset), none. Else the smallest
/// shift o (by |o|; on previous_offset's side where that side is free) with |lateral − o| ≥
/// clearance for every point in range, |o| ≤ max_offset and room_right ≤ o ≤ room_left. The
/// points' forbidden bands (lateral ± clearance) are merged after sorting, so the cost is
/// O(n log n) in the points in range.
NudgeResult ComputeNudge(const NudgeInput& input, const LateralNudgeParams& params);

std::string ToString(NudgeStatus status);

}  // namespace slipstream
