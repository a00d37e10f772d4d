#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/enum_names.h"
#include "planning/lateral_plan.h"
#include "planning/line_table.h"
#include "planning/trajectory_publisher.h"

namespace slipstream {

/// A predicted car at the rollout's steps (k = 0 … steps, at k · step s after the planning time),
/// on the track: what the space-time check compares the ego with.
struct ObjectTimeline {
  std::uint32_t id = 0;
  double length = 4.9, width = 1.9;      ///< m, its box
  std::vector<double> s, d;              ///< m, centreline s (wrapped) and offset at each step
  std::vector<double> v_s;               ///< m/s, its centreline rate
  std::vector<double> sigma_s, sigma_d;  ///< m, the prediction's σ along and across
};

/// How the ego is driven along a plan over the horizon and what counts as too close. Distances
/// between cars are in the track's frame: Δs along the centreline between box centres, Δd across.
struct RolloutParams {
  /// s. 7 rather than 5: a slow pair ahead is seen past, and a pass is started while there is
  /// room (seeds 1–100 at 5, 6, 7, 8 and 10 s: docs/experiments/predictive.md step 10).
  double horizon = 7.0;
  double step = 0.1;       ///< s
  double max_accel = 3.0;  ///< m/s², the car's forward acceleration in the rollout
  double max_decel = 6.0;  ///< m/s², its braking (the gap keeping's and the profile's)
  double ego_length = 4.9, ego_width = 1.9;  ///< m (the vehicle file's footprint)
  /// The car ahead in the plan's corridor is followed (the trajectory publisher's gap keeping)
  /// when its offset is within the two half widths plus this of the plan's at its s.
  double follow_margin = 0.5;  ///< m
  /// Too close: the boxes come within these margins of each other along and across the track.
  /// Along, the margin grows with the closing speed (it takes that long to react) and both grow
  /// with the prediction's σ (weighted, capped: the tracker's σ is for association, not a bound).
  double long_margin = 1.5;   ///< m
  double lat_margin = 0.5;    ///< m
  double closing_time = 0.3;  ///< s: margin per m/s of closing speed
  double sigma_weight = 0.3;
  double max_sigma_margin = 1.5;  ///< m
  /// A plan never puts the ego into a car's corridor in front of it closer than this time gap
  /// (at that car's speed): the NPCs do not brake for a car that cuts in.
  double cut_in_time_gap = 0.4;  ///< s
  /// m the box keeps inside the track limits.
  double limit_margin = 0.3;
  /// s over which the ego's error beside the plan at the start decays to zero (the controller
  /// closes it).
  double error_settle_time = 1.0;
  /// m/s: the ego may be this much faster than the speed at which the plan's bend saturates the
  /// tires where it is (PlanGripSpeedAt); beyond it the plan is one the car cannot brake for in
  /// time and would slide off (a transition that reverses a sideways move, asked at speed).
  double overspeed_margin = 1.0;
  /// A car moving sideways is followed from when it starts to move into the plan's corridor
  /// ahead of the ego (AheadWhenItMovesIn), not only once it is in it.
  bool follow_moving_in = true;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("horizon", horizon);
    a.Visit("step", step);
    a.Visit("max_accel", max_accel);
    a.Visit("max_decel", max_decel);
    // ego_length and ego_width are the vehicle file's.
    a.Visit("follow_margin", follow_margin);
    a.Visit("long_margin", long_margin);
    a.Visit("lat_margin", lat_margin);
    a.Visit("closing_time", closing_time);
    a.Visit("sigma_weight", sigma_weight);
    a.Visit("max_sigma_margin", max_sigma_margin);
    a.Visit("cut_in_time_gap", cut_in_time_gap);
    a.Visit("limit_margin", limit_margin);
    a.Visit("error_settle_time", error_settle_time);
    a.Visit("overspeed_margin", overspeed_margin);
    a.Visit("follow_moving_in", follow_moving_in);
  }
};

std::string Validate(const RolloutParams& params);

/// Why a rollout is infeasible.
enum class RolloutViolation {
  kNone,
  kCollision,   ///< within the margins of a car
  kCutIn,       ///< into a car's corridor in front of it, closer than the time gap
  kTrackLimit,  ///< the plan's box beyond the track limits
  kOverspeed,   ///< the ego faster than the plan's grip speed by more than overspeed_margin
};
inline constexpr EnumNames<RolloutViolation, 5> kRolloutViolationNames{
    {{RolloutViolation::kNone, "none"},
     {RolloutViolation::kCollision, "collision"},
     {RolloutViolation::kCutIn, "cut-in"},
     {RolloutViolation::kTrackLimit, "track-limit"},
     {RolloutViolation::kOverspeed, "overspeed"}}};

/// Where the ego is when the plan starts.
struct RolloutStart {
  double s = 0.0;      ///< m, centreline
  double speed = 0.0;  ///< m/s
  /// m, the car's offset minus the plan's at s (decays over error_settle_time).
  double lateral_error = 0.0;
};

struct RolloutResult {
  RolloutViolation violation = RolloutViolation::kNone;
  std::uint32_t object = 0;     ///< the car of a collision or cut-in
  double violation_time = 0.0;  ///< s after the start
  double progress = 0.0;        ///< m of centreline covered over the horizon
  double end_speed = 0.0;       ///< m/s
  /// m: the smallest separation of the boxes over the horizon, max(|Δs| − lengths/2,
  /// |Δd| − widths/2) over every car and step (+inf: no car).
  double min_clearance = INFINITY;
  bool lead_present = false;                ///< a car was followed at the start
  double lead_gap = 0.0, lead_speed = 0.0;  ///< then: ego centre to its tail, m; its m/s
  bool feasible() const { return violation == RolloutViolation::kNone; }
};

/// Reused between rollouts.
struct RolloutScratch {
  /// The plan's speed (PlanSpeedAt, braked at max_decel ahead of each drop) and grip speed
  /// (PlanGripSpeedAt) every 2 table spacings ahead of the ego.
  std::vector<double> speed, limit;
  std::vector<double> start_lateral;  ///< |Δd| to each car at the start
  std::vector<int> next_entry;        ///< IntoCorridorSteps of each car moving sideways
};

/// m between centres along the track under which the ego is too close to a car (the check's
/// longitudinal rule): the half lengths, long_margin, sigma_weight σ_s up to max_sigma_margin,
/// and closing_time per m/s of closing speed.
double LongitudinalNeed(const RolloutParams& params, double half_lengths, double sigma_s,
                        double closing);

/// Whether a car ahead (at s, offset d, v m/s over the ground, `ahead` m of centreline in front
/// of the ego at ego_speed) is in the plan's corridor: within `half_width` of the plan's offset
/// where the ego is when it comes within `catch_gap` m of it (the check's margin along the track)
/// at the closing speed, or at `horizon` s; a moving car has moved on by then. Not where the ego is
/// now: a plan that pulls out from behind a car far enough before it gets there passes it
/// instead of queueing behind it, and one that would still be behind it there follows it (and
/// brakes while it pulls out); a plan that moves in behind a car meets it there.
bool InCorridor(const LateralPlan& plan, const LineTable& table, double s, double d, double v,
                double ahead, double ego_speed, double half_width, double catch_gap,
                double horizon);

/// For a car predicted at offsets d[k] and centreline s[k] (k = 0 … n − 1), the first k' ≥ k at
/// which it is within half_width of the plan's offset at its s, for every k (−1: none), into
/// `next` (n long).
void IntoCorridorSteps(const LateralPlan& plan, const LineTable& table, std::span<const double> s,
                       std::span<const double> d, double half_width, std::span<int> next);

/// The first k at which such a car is within half_width of the plan's offset at its s (−1: none):
/// IntoCorridorSteps' entry for k = 0.
int FirstIntoCorridor(const LateralPlan& plan, const LineTable& table, std::span<const double> s,
                      std::span<const double> d, double half_width);

/// Whether a car moving sideways, predicted into the plan's corridor at step `entry` (of `step`
/// s, counted from now; IntoCorridorSteps), is still ahead of the ego then: at `car_s` (its s
/// then) against the ego driving on from ego_s at ego_speed. Such a car is followed from when it
/// starts to move across, not from when it is in the corridor: an NPC changing lanes 14 m ahead
/// at 7 m/s slower, seen in the ego's corridor only 0.3 s before the contact at 0.7 s of latency,
/// could not be braked for (seed 36; docs/experiments/predictive.md step 11).
bool AheadWhenItMovesIn(int entry, double car_s, double ego_s, double ego_speed, double step,
                        double track_length);

/// Drives the ego along `plan` for the horizon: at each step it aims at the plan's speed (braked
/// ahead of where it drops, at max_decel) capped by the gap keeping behind the nearest car in the
/// plan's corridor (InCorridor, or one moving into it: AheadWhenItMovesIn; GapSpeedLimit, the
/// same rules the published trajectory gets), at
/// most max_accel / max_decel away from its speed; and checks each step against every car (too
/// close, cut in), the plan against the track limits and the ego's speed against the plan's
/// limit where it is (overspeed), ending at the first violation.
RolloutResult Rollout(const LateralPlan& plan, const LineTable& table, const RolloutStart& ego,
                      std::span<const ObjectTimeline> objects, const RolloutParams& params,
                      const TrajectoryPublisherParams& publisher, RolloutScratch& scratch);

}  // namespace slipstream
