#pragma once

#include <span>
#include <string>
#include <vector>

#include "msgs/odometry.h"
#include "msgs/trajectory.h"
#include "perception/object_tracker.h"
#include "planning/lateral_plan.h"
#include "planning/line_table.h"
#include "planning/perceived_scan.h"
#include "planning/race_lines.h"
#include "planning/scan_record.h"
#include "planning/traffic_rollout.h"
#include "planning/trajectory_publisher.h"
#include "track/track.h"

namespace slipstream {

/// The predictive strategy (planning.strategy predictive): each scan, candidate plans — stay on
/// the current plan, or move to any of the four lines or beside them over a short and a long
/// transition — are
/// driven over the horizon against every predicted car (Rollout), and the cheapest that passes
/// the space-time check is taken.
struct PredictiveParams {
  /// Set by planning.strategy (not a key of its own).
  bool enabled = false;
  RolloutParams rollout;
  /// m/s²: the most a transition's bend adds to the line's lateral acceleration — it sets the
  /// short transition's length (MinTransitionLength), at least min_transition.
  double lateral_accel = 1.5;
  double min_transition = 80.0;  ///< m
  /// The long transition is the short one times this.
  double long_transition_ratio = 1.7;
  /// m: each line is also a target shifted this far to either side (0: the lines only) — room
  /// beside a car that sits between two lanes.
  double line_offset = 2.0;
  /// s per metre: the cost of driving beside a line rather than on it (a shifted line is a
  /// slower line than the one it shifts; the fastest line is the optimized one itself).
  double offset_cost = 0.05;
  /// Cost, in seconds: the time lost to the best candidate's progress over the horizon, plus the
  /// time still to lose regaining the plan's speed from the speed at the horizon, plus
  /// the target line's lap time over the fastest line's for terminal_distance metres after it
  /// (about the transition back to the fastest line once the car ahead is passed),
  /// plus risk_weight · exp(−clearance / risk_scale) (the closest approach), plus
  /// switch_penalty for a new plan (hysteresis: no dithering between equal candidates).
  double terminal_distance = 150.0;  ///< m
  double risk_weight = 0.5;          ///< s
  double risk_scale = 1.5;           ///< m
  double switch_penalty = 0.2;       ///< s
  /// s: a new plan is kept at least this long unless it fails the check (the predictions of
  /// cars near a choice move from scan to scan; without it the plan flips between near-equal
  /// candidates).
  double min_commit_time = 1.0;
  /// m: a car this far beside its plan (lagging it under braking, pushed off it) is replanned
  /// from where it is and where it is heading.
  double replan_error = 1.0;
  /// m: a tentative track (seen, not yet confirmed: perception.tracker.confirm_hits) matched in
  /// this scan within this distance of the ego is planned around too; 0, only confirmed tracks.
  /// Confirmation guards the speeds read off a track, but a car that appears inside the stopping
  /// distance (the blind-zone start: car A 15 m ahead, closing at 10 m/s) cannot wait the two
  /// scans for it. Far tentative tracks are left out: a car at 40–60 m has 1–4 points on the
  /// competition sensor and is matched in one scan and not the next, which would flip the plan.
  double tentative_range = 0.0;

  template <typename Archive>
  void Serialize(Archive& a) {
    // enabled is the strategy's.
    a.Visit("rollout", rollout);
    a.Visit("lateral_accel", lateral_accel);
    a.Visit("min_transition", min_transition);
    a.Visit("long_transition_ratio", long_transition_ratio);
    a.Visit("line_offset", line_offset);
    a.Visit("offset_cost", offset_cost);
    a.Visit("terminal_distance", terminal_distance);
    a.Visit("risk_weight", risk_weight);
    a.Visit("risk_scale", risk_scale);
    a.Visit("switch_penalty", switch_penalty);
    a.Visit("min_commit_time", min_commit_time);
    a.Visit("replan_error", replan_error);
    a.Visit("tentative_range", tentative_range);
  }
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const PredictiveParams& params);

/// One candidate of a planning cycle and how it fared.
struct PlanCandidate {
  LateralPlan plan;
  bool keep = false;  ///< the plan already followed
  RolloutResult rollout;
  double cost = INFINITY;  ///< s (finite only when feasible)
};

/// What one planning cycle decided.
struct PredictiveDecision {
  /// keep, switch, blocked (none feasible: the one failing latest, behind the car ahead) or paused
  /// (the plan is kept within min_commit_time of its choice).
  LaneDecisionReason reason = LaneDecisionReason::kKeep;
  std::size_t chosen = 0;  ///< into candidates
  std::vector<PlanCandidate> candidates;
  int feasible = 0;
};

/// The fallback when no candidate passes: the one whose violation comes latest (the most time
/// to react, and a way out where the plan followed has none: it overshoots the track limits, or a
/// car moves across it); the first of those tied (the plan followed, candidates[0]).
std::size_t LatestFailing(std::span<const PlanCandidate> candidates);

/// "keep", "inner 171 m", "outer-2 171 m" (2 m right of the outer lane), "follow" (none
/// feasible: the plan followed is the one failing latest) or "follow inner 171 m" (another is).
std::string CandidateName(const PlanCandidate& candidate, LaneDecisionReason reason);

/// The predictive planner: plain state (the plan being followed) and decisions.
class PredictivePlanner {
 public:
  /// `track` and `lines` must outlive the planner.
  PredictivePlanner(const Track& track, const RaceLines& lines, const PredictiveParams& params,
                    const TrajectoryPublisherParams& publisher);

  /// Plans on a delivered scan (its predicted cars, scan.objects) with the car at `odometry`.
  ScanRecord Plan(const PerceivedScan& scan, const msgs::Odometry& odometry);

  /// One planning cycle on these predicted cars: the candidates, their rollouts and the choice;
  /// the chosen plan becomes the one followed.
  const PredictiveDecision& Decide(std::span<const PredictedObject> objects,
                                   const msgs::Odometry& odometry);

  /// The plan's trajectory ahead of the car at `odometry`, 1 m apart: its offset, heading and
  /// curvature from the plan, its speed from PlanSpeedAt (braked ahead of each drop), capped
  /// behind the nearest predicted car in its corridor (moved on to odometry.stamp).
  msgs::Trajectory Trajectory(const msgs::Odometry& odometry);

  const LateralPlan& plan() const { return plan_; }
  EgoLane selected_line() const { return plan_.target; }
  const LineTable& table() const { return table_; }

 private:
  void BuildTimelines(std::span<const PredictedObject> objects, double stamp, double ego_s);
  LeadVehicle LeadAt(double stamp, double ego_s, double ego_speed) const;

  const Track* track_;
  LineTable table_;
  PredictiveParams params_;
  TrajectoryPublisherParams publisher_;
  bool have_plan_ = false;
  LateralPlan plan_;
  double plan_since_ = -INFINITY;  // s, when plan_ was chosen
  double s_hint_ = -1.0;
  FrenetPoint ego_;                       // the car on the track at the last Decide
  std::vector<PredictedObject> objects_;  // the last scan's, for the gap keeping
  std::vector<ObjectTimeline> timelines_;
  double timelines_stamp_ = 0.0;  // s, their step 0
  PredictiveDecision decision_;
  RolloutScratch scratch_;
};

}  // namespace slipstream
