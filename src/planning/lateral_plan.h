#pragma once

#include <array>
#include <cstdint>

#include "planning/ego_lane.h"
#include "planning/line_table.h"

namespace slipstream {

/// A line's offset at a centreline s and its first two derivatives by s.
struct LateralSample {
  double d = 0.0;   ///< m, left of the centreline > 0
  double d1 = 0.0;  ///< dd/ds
  double d2 = 0.0;  ///< d²d/ds², 1/m
};

/// Where the predictive planner has the car drive, as an offset from the centreline: one of the
/// four lines (`target`), reached from wherever the car was by a transition over `length` metres
/// of centreline from `s_start` — the target's offset plus a quintic q(a), a = s − s_start, that
/// starts at the offset, slope and curvature the car had (so a new plan continues the old one to
/// the second derivative) and ends at zero with zero slope and curvature (Werling et al., ICRA
/// 2010, "Optimal trajectory generation for dynamic street scenarios in a Frenét frame": the
/// jerk-optimal lateral move is a quintic). length 0: on the target line. The target may be a
/// line beside one of the four: its offset plus `offset`.
struct LateralPlan {
  EgoLane target = EgoLane::kOuter;
  double offset = 0.0;        ///< m, added to the target line's offset (a line beside it)
  double s_start = 0.0;       ///< m, centreline s where the transition starts
  double length = 0.0;        ///< m of centreline
  std::array<double, 6> q{};  ///< q(a) = Σ q[k] a^k over [0, length]
  /// Bit k (EgoLane): line k's speed bounds the transition (the lines it moves between).
  std::uint8_t speed_lines = 0;
};

/// m of centreline from the transition's start (periodic, in [−length/2, length/2) of the lap).
double TransitionDistance(const LateralPlan& plan, const LineTable& table, double s);

/// True while s lies on the plan's transition.
bool InTransition(const LateralPlan& plan, const LineTable& table, double s);

/// Line `line`'s offset at s, with its slope and curvature by finite differences of its samples.
LateralSample LineOffsetAt(const LineTable& table, EgoLane line, double s);

/// The plan's target line (its line shifted by its offset) at s.
LateralSample TargetOffsetAt(const LateralPlan& plan, const LineTable& table, double s);

/// The plan's offset at centreline s (its derivatives too: PlanOffsetAt).
double PlanD(const LateralPlan& plan, const LineTable& table, double s);

/// The plan's offset at centreline s.
LateralSample PlanOffsetAt(const LateralPlan& plan, const LineTable& table, double s);

/// The speed the plan may be driven at at s (m/s, before any braking for what lies ahead): on the
/// transition the lowest of its speed lines' profiles and of the speed at which the bent line's
/// curvature (the target's plus q'') saturates the tires (LateralSpeedLimit with the lines'
/// limits); after it, the target line's profile.
double PlanSpeedAt(const LateralPlan& plan, const LineTable& table, double s);

/// 1/m: the plan's curvature at s for the tires — its target line's, plus the transition's bend
/// (q'') while on it.
double PlanCurvatureAt(const LateralPlan& plan, const LineTable& table, double s);

/// The speed at which the plan's curvature at s (its target line's, plus the transition's bend
/// while on it) saturates the tires alone (LateralSpeedLimit with the lines' limits): faster than
/// this the car slides, whatever the profile.
double PlanGripSpeedAt(const LateralPlan& plan, const LineTable& table, double s);

/// A transition from `from` (the car's offset, slope and curvature at s_start) to `target`
/// (shifted by `offset`) over `length` m (> 0).
LateralPlan MakeTransition(const LineTable& table, double s_start, const LateralSample& from,
                           EgoLane target, double length, std::uint8_t speed_lines,
                           double offset = 0.0);

/// The shortest transition that moves `shift` metres sideways at `speed` with at most
/// `lateral_accel` of extra lateral acceleration: the quintic's peak curvature is
/// 10/√3 · shift / length² (at zero end slopes), so length = speed √(5.774 |shift| / a).
double MinTransitionLength(double shift, double speed, double lateral_accel);

}  // namespace slipstream
