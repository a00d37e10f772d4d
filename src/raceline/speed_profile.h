#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "raceline/ggv_envelope.h"

namespace slipstream {

/// What limits a car's speed along a line: a point-mass model with a g-g(v) friction limit that
/// grows with downforce and with the road's banking, drag, rolling resistance, a power- and
/// force-limited drive on one axle, brakes and a top speed. Defaults: the Dallara AV-21 of
/// data/vehicles/dallara_av21.yaml with the simulator's μ = 0.5 (io/vehicle_limits.h derives
/// these from any vehicle file).
struct SpeedProfileParams {
  double gravity = 9.81;
  double mass = 815.0;
  /// Tire friction coefficient μ: the tires give at most μ times their normal load, in any
  /// direction, within the friction ellipse below.
  double friction = 0.5;
  /// Exponent p of the friction ellipse (|a_x|/a_max)^p + (|a_y|/a_max)^p ≤ 1: 2 is the circle,
  /// larger values square it off (TUM's `dyn_model_exp`, 1..2 in their configs).
  double friction_exponent = 2.0;
  /// Downforce per speed squared, N/(m/s)²: ½ ρ (−C_L A) summed over the axles.
  double downforce_coefficient = 0.5 * 1.2 * (0.65 + 1.18);
  /// Drag per speed squared, N/(m/s)²: ½ ρ C_D A.
  double drag_coefficient = 0.5 * 1.2 * 0.858;
  double rolling_resistance = 0.015;  ///< × normal load
  double max_power = 352700.0;        ///< W at the driven wheels
  double max_drive_force = 9000.0;    ///< N
  double max_brake_force = 16000.0;   ///< N, all wheels
  /// Share of the normal load on the driven axle (rear-wheel drive): of the weight (l_f / L) and
  /// of the downforce (rear −C_L A / total). Only that axle's grip can drive the car forward;
  /// load transfer under acceleration is neglected.
  double drive_weight_share = 1.6785 / 2.9718;
  double drive_downforce_share = 1.18 / (0.65 + 1.18);
  double max_speed = 48.0;  ///< m/s, the governor
  /// Use the road's bank angle (apparent gravity in the road plane); false reproduces tools that
  /// ignore banking, such as TUM's.
  bool use_banking = true;
  /// The car's own g-g-v envelope. When set, it replaces the point mass above (friction, the
  /// ellipse, downforce, drag, rolling resistance, drive and brakes) in every limit; gravity along
  /// the grade, the governor and use_banking still apply.
  std::shared_ptr<const GgvEnvelope> envelope;
  /// With an envelope: plan at this fraction of it. A point at lateral acceleration a_y is limited
  /// to envelope_fraction × lateral_max, and is given the longitudinal range the envelope has at
  /// the lateral ratio a_y / (envelope_fraction × lateral_max), braking × envelope_fraction: full
  /// power on the straights, the speed held at the scaled limit, braking with the same margin.
  double envelope_fraction = 1.0;
};

/// The same limits with the tires' grip scaled: the friction of the point mass, or the fraction of
/// the envelope.
SpeedProfileParams ScaleGrip(const SpeedProfileParams& params, double scale);

/// Empty when valid, else "FIELD: RULE" for the first field that breaks its rule.
std::string Validate(const SpeedProfileParams& params);

/// One point of a closed line, in driving order.
struct LinePoint {
  double ds = 0.0;         ///< m, arc length to the next point (the last one: to the first)
  double curvature = 0.0;  ///< 1/m, signed, > 0 turning left
  /// Road bank angle under the point, rad, TUM's sign (right-hand roll about the driving
  /// direction: < 0 lowers the left side, the banking of a left turn).
  double banking = 0.0;
  double grade = 0.0;  ///< dz/ds along the line, > 0 uphill
};

enum class SpeedProfileStatus { kOk, kInvalidInput, kInfeasible };

struct SpeedProfile {
  SpeedProfileStatus status = SpeedProfileStatus::kInvalidInput;
  std::string message;
  std::vector<double> speed;          ///< m/s at each point
  std::vector<double> acceleration;   ///< m/s², (v_{i+1}² − v_i²) / 2 ds_i
  std::vector<double> lateral_limit;  ///< m/s, the steady-cornering speed limit at each point
  double lap_time = 0.0;              ///< s, Σ 2 ds_i / (v_i + v_{i+1})
  /// m/s at the end of the lap: speed[0] for a flying lap, the speed over the line from rest.
  double finish_speed = 0.0;
};

/// The most the car can speed up (AccelerationLimit) or slow down (DecelerationLimit, > 0) at a
/// point at speed² `speed_squared`, m/s²: what the friction ellipse leaves after cornering, the
/// drive's power and force, the brakes, net of drag, rolling resistance and grade. The passes
/// below use these; a controller can bound its commands by them.
double AccelerationLimit(const LinePoint& point, double speed_squared,
                         const SpeedProfileParams& params);
double DecelerationLimit(const LinePoint& point, double speed_squared,
                         const SpeedProfileParams& params);

/// Speed at which the tires are exactly saturated by cornering alone (no longitudinal force),
/// capped at the top speed. Closed form: the lateral force in the road plane and the normal load
/// are both linear in v², so the limit is the end of an interval in v². Negative when the point
/// cannot be driven at any speed (a bank steeper than the friction holds).
double LateralSpeedLimit(const LinePoint& point, const SpeedProfileParams& params);

/// How the lap begins: flying (the lap after a lap, speeds that close on themselves) or from rest
/// at the first point (a race's first lap: the finish is the first point again, crossed at speed).
enum class LapStart { kFlying, kStanding };

/// Forward (acceleration) and backward (braking) passes of a closed lap under the friction ellipse,
/// started at the point of the lowest lateral limit and run twice round so that the lap closes on
/// itself (the method of TUM's trajectory_planning_helpers calc_vel_profile, with banking,
/// downforce and a driven axle added). Explicit in v²: a segment's acceleration limit is taken at
/// the speed already known at one end, accurate to O(ds) at 1 m spacing. With LapStart::kStanding
/// the passes run once, the forward one from v = 0 at the first point and the backward one from the
/// finish (no braking past the line); speed[0] = 0 and the last acceleration reaches the finish.
SpeedProfile ComputeSpeedProfile(std::span<const LinePoint> line, const SpeedProfileParams& params,
                                 LapStart start = LapStart::kFlying);

/// The lap time of ComputeSpeedProfile and its derivatives by every point's inputs, for optimizing
/// a line for lap time (raceline/min_time.h). Reverse mode (the adjoint) through the passes: each
/// speed the passes lowered came from one neighbour's speed and one point's limit, so the lap
/// time's sensitivity flows back along that chain, ending at the lateral limits it started from;
/// the limits' own derivatives by speed and curvature are central differences of
/// AccelerationLimit, DecelerationLimit and LateralSpeedLimit (by grade, closed form: only gravity
/// along the road depends on it). The lap time is piecewise smooth in these inputs (each min of the
/// passes can switch): this is its gradient where it is smooth and the gradient of the branch taken
/// where a min is tied. O(n), about the cost of a few profiles.
///
/// `smoothing` > 0 (m²/s² per metre) computes instead a smooth surrogate and its exact gradient:
/// every min of the passes (and the governor's cap on the lateral limit) becomes the soft min
/// −τ log(e^{−a/τ} + e^{−b/τ}) with τ = smoothing × the segment's length, which lies at most
/// τ log 2 below the min (and is kept ≥ 0). The exact lap time is
/// piecewise smooth with switches a few micrometres of line apart (which point limits which
/// speed), so a descent on it stalls in steps of that size; the surrogate's gradient is
/// informative over a trust region of metres (Nesterov 2005, "Smooth minimization of non-smooth
/// functions", Math. Programming 103, for the log-sum-exp smoothing of a max).
struct LapTimeGradient {
  SpeedProfile profile;
  std::vector<double> d_ds;         ///< ∂T/∂ds_i, s/m
  std::vector<double> d_curvature;  ///< ∂T/∂κ_i, s·m
  std::vector<double> d_grade;      ///< ∂T/∂grade_i, s
};

class LapTimeGradientWorkspace;

/// `workspace`, when given, keeps the passes' tape (tens of bytes per point and pass) between
/// calls, so that an optimizer's iterations do not allocate and fault in megabytes each.
LapTimeGradient ComputeLapTimeGradient(std::span<const LinePoint> line,
                                       const SpeedProfileParams& params,
                                       LapStart start = LapStart::kFlying, double smoothing = 0.0,
                                       LapTimeGradientWorkspace* workspace = nullptr);

class LapTimeGradientWorkspace {
 public:
  LapTimeGradientWorkspace();
  ~LapTimeGradientWorkspace();
  LapTimeGradientWorkspace(LapTimeGradientWorkspace&&) noexcept;
  LapTimeGradientWorkspace& operator=(LapTimeGradientWorkspace&&) noexcept;

 private:
  friend LapTimeGradient ComputeLapTimeGradient(std::span<const LinePoint>,
                                                const SpeedProfileParams&, LapStart, double,
                                                LapTimeGradientWorkspace*);
  struct Buffers;
  std::unique_ptr<Buffers> buffers_;
};

}  // namespace slipstream
