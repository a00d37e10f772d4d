#pragma once

#include "raceline/ggv_envelope.h"
#include "sim/vehicle_params.h"

namespace slipstream {

/// A quasi-steady operating point of the simulated car: moving at `speed` along a circle (or a
/// straight) with the centripetal acceleration `lateral`, while speeding up along its path at
/// `longitudinal`, on a road banked by `bank` toward the inside of the turn.
struct SteadyStateQuery {
  double speed = 0.0;         ///< m/s along the path
  double lateral = 0.0;       ///< m/s², v²/R in the horizontal plane, ≥ 0
  double longitudinal = 0.0;  ///< m/s² along the path, < 0 braking
  double bank = 0.0;          ///< rad, > 0 lowers the inside of the turn (a banked oval's turn)
};

/// What holds the operating point, or which rule of the car breaks it.
enum class SteadyStateLimit {
  kNone,          ///< the car holds the point
  kFrontGrip,     ///< the front axle's lateral force is beyond its tire's peak
  kRearGrip,      ///< the rear axle's lateral force is beyond its tire's peak
  kRearTraction,  ///< the rear's drive force is beyond what traction control leaves it
  kFrontBrake,    ///< the front brake force is beyond what ABS leaves it
  kRearBrake,     ///< the rear brake force is beyond what ABS leaves it
  kPowertrain,    ///< beyond the drive force, the power or the brakes
  kSteering,      ///< beyond the steering travel
  kNoNormalLoad,  ///< the road does not press the tires (a bank steeper than the turn needs)
};

/// The car's state and forces at a feasible point (at an infeasible one: where the solve stopped).
/// Body frame, the sign convention of a left turn.
struct SteadyState {
  SteadyStateLimit limit = SteadyStateLimit::kNone;
  double steering = 0.0;       ///< rad, front wheel angle
  double vx = 0.0;             ///< m/s, body frame
  double vy = 0.0;             ///< m/s, body frame (the side slip: < 0 in a left turn at the limit)
  double yaw_rate = 0.0;       ///< rad/s
  double front_slip = 0.0;     ///< rad
  double rear_slip = 0.0;      ///< rad
  double front_normal = 0.0;   ///< N
  double rear_normal = 0.0;    ///< N
  double front_lateral = 0.0;  ///< N, wheel frame
  double rear_lateral = 0.0;   ///< N
  double front_longitudinal = 0.0;  ///< N, < 0 braking
  double rear_longitudinal = 0.0;   ///< N
  bool Feasible() const { return limit == SteadyStateLimit::kNone; }
};

/// Solves the steady state of sim/vehicle_model.h's dynamic single-track model at the query's
/// point: all three body accelerations balanced (Milliken & Milliken, Race Car Vehicle Dynamics,
/// ch. 5, "steady-state cornering"), the tire forces on the stable branch of each axle's Pacejka
/// curve, the longitudinal forces within traction control / ABS's room on each axle's friction
/// circle. The model's own rules, not a point mass: each axle carries its static share of the
/// weight and its own downforce, the yaw balance fixes each axle's share of the lateral force
/// (l_r / L at the front), and the rear's drive force must also pay for the side slip's induced
/// drag (−m v_y r) and the front tire's force tilted by the steering. The kinematic blend of low
/// speeds is not modelled: below `kinematic_blend_high` this is the dynamic model's answer.
SteadyState SolveSteadyState(const VehicleParams& params, const SteadyStateQuery& query);

/// The largest centripetal acceleration the car holds at constant speed on the bank, m/s²
/// (bisection on SolveSteadyState to 1e-6 m/s²). 0 when it cannot even go straight.
double MaxSteadyLateral(const VehicleParams& params, double speed, double bank);

/// The range of path accelerations the car holds at a lateral acceleration, m/s²: [min, max]
/// (bisection to 1e-6 m/s²). `include_powertrain` false leaves out the drive-force, power and
/// brake-force limits (what the tires alone allow). Empty (min > max) when no longitudinal
/// acceleration holds the lateral one.
struct LongitudinalRange {
  double min = 0.0;
  double max = 0.0;
};
LongitudinalRange SteadyLongitudinalRange(const VehicleParams& params, double speed, double bank,
                                          double lateral, bool include_powertrain = true);

/// The grid ComputeGgvEnvelope samples. Defaults: every 2 m/s to the governor, banks from 0.1 rad
/// against the turn to 0.2 rad with it (IMS's turns are banked 9.2°, 0.16 rad), and lateral ratios
/// dense near the limit where the longitudinal range closes.
struct GgvGrid {
  double speed_step = 2.0;  ///< m/s, from 0 to the governor's max_speed (which is always a point)
  std::vector<double> banks = {-0.1, -0.05, 0.0, 0.05, 0.1, 0.15, 0.2};
  std::vector<double> lateral_ratios = {0.0, 0.25, 0.5, 0.75, 0.9, 1.0};
};

/// The car's g-g-v envelope: MaxSteadyLateral and SteadyLongitudinalRange on the grid. Speeds
/// below 1 m/s are evaluated at 1 m/s (the model's slip angles need the car moving). About
/// 0.2 s for the default grid (`slipstream ggv` prints the time it took).
GgvEnvelope ComputeGgvEnvelope(const VehicleParams& params, const GgvGrid& grid = {});

}  // namespace slipstream
