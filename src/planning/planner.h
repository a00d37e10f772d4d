#pragma once

#include <array>
#include <string>
#include <vector>

#include "geometry/sampled_frenet.h"
#include "msgs/odometry.h"
#include "msgs/trajectory.h"
#include "planning/ego_lane.h"
#include "planning/lane_selector.h"
#include "planning/lateral_nudge.h"
#include "planning/perceived_scan.h"
#include "planning/predictive_planner.h"
#include "planning/race_lines.h"
#include "planning/scan_record.h"
#include "planning/trajectory_publisher.h"
#include "track/track.h"

namespace slipstream {

/// The planner's parameters: the paper's lane-switch state machine, the lateral nudge (off: the
/// paper's stack), the trajectory publisher's gap keeping and the predictive strategy.
struct PlannerParams {
  LaneSelectorParams selector;
  LateralNudgeParams nudge;
  TrajectoryPublisherParams publisher;
  /// The predictive strategy's (planning.strategy predictive: PredictivePlanner instead).
  PredictiveParams predictive;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("selector", selector);
    a.Visit("nudge", nudge);
    a.Visit("publisher", publisher);
    a.Visit("predictive", predictive);
  }
};

/// Empty when valid, else "FIELD: RULE" with the field's path (selector.pause_scans: ...).
std::string Validate(const PlannerParams& params);

/// The planner of the paper's stack and its additions, as plain state and decisions: on each
/// delivered scan it selects a line (LaneSelector: a lane or the optimized line), estimates the
/// car ahead (its gap and speed from successive scans) and, with the nudge, shifts the selected
/// line's path away from a car that reaches into it; at each control step it publishes that
/// line's trajectory with the gap keeping and the shift ramped to where the car is now.
///
/// The car ahead is the nearest obstacle in the lane being followed or in the lane the ego is
/// still in (the nearer of the two) — with the nudge, in the shifted path's corridor or the ego's
/// own line's. Its speed is v_ego + Δgap/Δt between two scans on the same lane, halved toward the
/// last estimate each scan; a car not seen before gets the ego's speed.
class Planner {
 public:
  /// `track` and `lines` must outlive the planner.
  Planner(const Track& track, const RaceLines& lines, const PlannerParams& params);

  /// Plans on a delivered scan with the car where `odometry` (the latest) has it now.
  ScanRecord Plan(const PerceivedScan& scan, const msgs::Odometry& odometry);

  /// The selected line's trajectory ahead of the car at `odometry`, with the gap keeping behind
  /// the car ahead (its gap moved on at its estimated speed since the scan) and the path shift
  /// ramped at its lateral rate to odometry.stamp.
  msgs::Trajectory Trajectory(const msgs::Odometry& odometry);

  EgoLane selected_line() const { return selector_state_.lane; }
  const LeadVehicle& lead() const { return lead_; }
  const PlannerParams& params() const { return params_; }

 private:
  /// The nudge against one of the four lines (relative_ and ego_lateral_ are left against it;
  /// ego_now_ must be this scan's).
  NudgeResult NudgeAgainst(std::size_t line, const PerceivedScan& scan, double previous);
  /// The shift of the selected line's path as the controller is given it now.
  PathShift PublishedShift() const;
  /// LaneSelectorInput::held_up for the line NudgeAgainst last ran against.
  bool HeldUp(const PerceivedScan& scan, EgoLane line, const msgs::Odometry& odometry) const;
  /// The gap to the nearest obstacle point ahead in the published path's corridor (+inf: none).
  double LeadGap(const PerceivedScan& scan, const msgs::Odometry& odometry) const;
  /// Moves the lead estimate on with this scan's gap to the car followed in `follow`.
  void UpdateLead(double gap, EgoLane follow, double stamp, double ego_speed);

  const Track* track_;
  const RaceLines* lines_;
  PlannerParams params_;
  LaneSelectorState selector_state_;
  bool have_counts_ = false;
  std::array<int, 3> previous_counts_{};
  LeadVehicle lead_;
  double lead_stamp_ = -1.0;
  EgoLane lead_lane_ = EgoLane::kOuter;
  double nudge_target_ = 0.0;  // m, from the latest scan
  double nudge_at_ego_ = 0.0;  // m, moving toward the target at the lateral rate
  double last_control_stamp_ = 0.0;
  bool changing_lanes_ = false;  // the shift ramps from the car to a new line
  std::array<long, 4> nudge_hints_{-1, -1, -1, -1};
  std::array<bool, 4> previous_no_room_{};
  std::vector<double> window_ahead_, window_d_;  // NudgeAgainst's scratch
  std::vector<PathPoint> relative_;
  FrenetPoint ego_now_;       // the car on the track when the latest scan was planned
  double ego_lateral_ = 0.0;  // the car's offset from the line NudgeAgainst last used, now
  double ego_ahead_ = 0.0;    // and how far it has come since the scan, along the track
  std::array<long, 4> path_hints_{-1, -1, -1, -1};
};

}  // namespace slipstream
