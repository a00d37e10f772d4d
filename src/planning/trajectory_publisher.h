#pragma once

#include <string>

#include "msgs/trajectory.h"
#include "planning/lane_path.h"

namespace slipstream {

/// What perception says about the car ahead in the ego's lane.
struct LeadVehicle {
  bool present = false;
  double gap = 0.0;    ///< m from base_link to its nearest point
  double speed = 0.0;  ///< m/s, estimated
};

struct TrajectoryPublisherParams {
  int points = 160;  ///< 1 m apart
  /// Gap keeping behind a lead car (the "brake and wait" of the paper, as a speed limit): the
  /// planned speed is at most v_lead + gain (gap − standstill − time_gap v_lead), and the
  /// deceleration that asks for is spread over the trajectory.
  double standstill_gap = 12.0;  ///< m (base_link to the lead's tail: a car length and a margin)
  double time_gap = 0.5;         ///< s
  double gap_gain = 0.5;         ///< 1/s
  double max_decel = 6.0;        ///< m/s², the deceleration the gap limit may ask for

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("points", points);
    a.Visit("standstill_gap", standstill_gap);
    a.Visit("time_gap", time_gap);
    a.Visit("gap_gain", gap_gain);
    a.Visit("max_decel", max_decel);
  }
};

std::string Validate(const TrajectoryPublisherParams& params);

/// A sideways shift of the published path (the lateral nudge): `at_ego` where the ego is, ramping
/// at `lateral_rate` (m/s at the ego's speed) to `target` and holding it. Zero: the lane itself.
struct PathShift {
  double at_ego = 0.0;        ///< m, > 0 to the left of the lane
  double target = 0.0;        ///< m
  double lateral_rate = 1.5;  ///< m/s
};

/// The gap keeping's speed limit behind `lead` (m/s, INFINITY without one): v_lead + gap_gain
/// (gap − standstill_gap − time_gap v_lead), at least 0.
double GapSpeedLimit(const LeadVehicle& lead, const TrajectoryPublisherParams& params);

/// Caps `trajectory`'s speeds (points `spacing` apart from the ego) behind `lead`: from the ego's
/// speed down to GapSpeedLimit at max_decel, then that limit (no change without a lead).
void CapBehindLead(msgs::Trajectory& trajectory, double ego_speed, const LeadVehicle& lead,
                   const TrajectoryPublisherParams& params);

/// The shift `distance` metres ahead of the ego along the ramp: the ego covers ego_speed /
/// lateral_rate metres per metre of shift (at least 5 m/s, so that a slow car does not get a
/// step).
double ShiftAt(const PathShift& shift, double distance, double ego_speed);

/// The selected lane's waypoints ahead of the ego with that lane's speed profile, capped behind a
/// lead car, and shifted sideways by `shift`. `hint` keeps the search O(1) along the lap (in/out,
/// −1 for the first call).
msgs::Trajectory PublishTrajectory(const LanePath& lane, const Vec2& ego_base, double ego_speed,
                                   const LeadVehicle& lead, const TrajectoryPublisherParams& params,
                                   long& hint, const PathShift& shift = {});

}  // namespace slipstream
