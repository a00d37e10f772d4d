#include "sim/steady_state.h"

#include <algorithm>
#include <cmath>

namespace slipstream {
namespace {

constexpr double kGravity = 9.81;  // the model's (sim/vehicle_model.cc)
constexpr double kPi = 3.14159265358979323846;

// The peak of sin(C atan(x)) over x ≥ 0: 1 once C atan reaches π/2, else at x → ∞.
double PeakRatio(const TireParams& tire) {
  return tire.shape_c >= 1.0 ? 1.0 : std::sin(tire.shape_c * kPi / 2.0);
}

// The slip angle on the stable branch at which the magic formula gives `ratio` of μ F_z
// (|ratio| ≤ PeakRatio), odd in ratio: C atan(x) = asin(ratio) fixes x, then
// x = (1 − E) Bα + E atan(Bα) is solved for Bα by Newton's method (monotone for E ≤ 1).
double InverseSlip(double ratio, const TireParams& tire) {
  const double sign = ratio < 0.0 ? -1.0 : 1.0;
  const double x = std::tan(std::asin(std::min(std::abs(ratio), 1.0)) / tire.shape_c);
  const double e = tire.curvature_e;
  double y = x;
  for (int i = 0; i < 30; ++i) {
    const double h = (1.0 - e) * y + e * std::atan(y) - x;
    const double dh = (1.0 - e) + e / (1.0 + y * y);
    const double step = h / dh;
    y -= step;
    if (std::abs(step) < 1e-13 * (1.0 + std::abs(y))) break;
  }
  return sign * y / tire.stiffness_b;
}

double Room(double mu_fz, double fy) { return std::sqrt(std::max(0.0, mu_fz * mu_fz - fy * fy)); }

SteadyState Solve(const VehicleParams& p, const SteadyStateQuery& q, bool powertrain) {
  const double lf = p.cg_to_front_axle, lr = p.cg_to_rear_axle, wheelbase = lf + lr;
  const double v = std::max(q.speed, 0.5);  // the model's slip angles need the car moving
  const double cos_b = std::cos(q.bank), sin_b = std::sin(q.bank);
  const double r = q.lateral / v;  // a circle: a = v r
  SteadyState s;
  s.yaw_rate = r;
  double vy = 0.0, steering = 0.0, fx_front = 0.0;
  SteadyStateLimit grip = SteadyStateLimit::kNone;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double vx = std::sqrt(std::max(v * v - vy * vy, 0.25 * v * v));
    // Normal loads as the model computes them (its roll is −bank for a left turn).
    const double weight_normal = p.mass * std::max(0.0, kGravity * cos_b + vx * r * sin_b);
    const double aero = 0.5 * p.air_density * vx * vx;
    const double fz_front = weight_normal * lr / wheelbase + aero * p.downforce_front;
    const double fz_rear = weight_normal * lf / wheelbase + aero * p.downforce_rear;
    s.front_normal = fz_front;
    s.rear_normal = fz_rear;
    s.vx = vx;
    if (fz_front <= 0.0 || fz_rear <= 0.0) {
      s.limit = SteadyStateLimit::kNoNormalLoad;
      return s;
    }
    // Body accelerations of a car whose side slip angle stays constant while its speed changes at
    // `longitudinal`: v̇_x = a vx/v and v̇_y = a vy/v, so the model's a_x = v̇_x − v_y r and
    // a_y = v̇_y + v_x r (horizontal plane); the tires supply them and hold against gravity in
    // the road plane.
    const double ax_dyn = q.longitudinal * vx / v - vy * r;
    const double ay_dyn = q.longitudinal * vy / v + vx * r;
    const double fy_body = p.mass * (ay_dyn * cos_b - kGravity * sin_b);
    const double fx_body = p.mass * ax_dyn;
    // Yaw balance: the front's lateral force in the body frame carries l_r / L of the total.
    const double cos_d = std::cos(steering), sin_d = std::sin(steering);
    const double fy_rear = fy_body * lf / wheelbase;
    const double fy_front = (fy_body * lr / wheelbase - fx_front * sin_d) / cos_d;
    const double drag = 0.5 * p.air_density * p.drag_area * v * v;
    const double rolling = p.rolling_resistance * (fz_front + fz_rear);
    // All the longitudinal tire force the balance needs, in body x: the front's steered force
    // tilts backwards by the steering angle.
    const double needed = fx_body + drag + rolling + fy_front * sin_d;
    double fx_rear = needed;
    double new_fx_front = 0.0;
    if (needed < 0.0) {  // brakes, split by the model's fixed share
      const double share = p.brake_front_share;
      const double total = needed / (share * cos_d + (1.0 - share));
      new_fx_front = share * total;
      fx_rear = (1.0 - share) * total;
    }
    const double mu_front = p.friction * fz_front, mu_rear = p.friction * fz_rear;
    s.front_lateral = fy_front;
    s.rear_lateral = fy_rear;
    s.front_longitudinal = new_fx_front;
    s.rear_longitudinal = fx_rear;
    // Beyond an axle's peak there is no steady state; the solve goes on at the peak so that the
    // iteration's last pass decides with converged loads.
    const double front_peak = PeakRatio(p.front_tire), rear_peak = PeakRatio(p.rear_tire);
    grip = std::abs(fy_front) > front_peak * mu_front ? SteadyStateLimit::kFrontGrip
           : std::abs(fy_rear) > rear_peak * mu_rear  ? SteadyStateLimit::kRearGrip
                                                      : SteadyStateLimit::kNone;
    const double front_slip =
        InverseSlip(std::clamp(fy_front / mu_front, -front_peak, front_peak), p.front_tire);
    const double rear_slip =
        InverseSlip(std::clamp(fy_rear / mu_rear, -rear_peak, rear_peak), p.rear_tire);
    // α_r = −atan((v_y − l_r r)/v_x) and α_f = δ − atan((v_y + l_f r)/v_x), solved for v_y, δ.
    const double new_vy = lr * r - vx * std::tan(rear_slip);
    const double new_steering = front_slip + std::atan((new_vy + lf * r) / vx);
    s.front_slip = front_slip;
    s.rear_slip = rear_slip;
    const double change = std::abs(new_vy - vy) + std::abs(new_steering - steering) +
                          1e-3 * std::abs(new_fx_front - fx_front);
    vy = new_vy;
    steering = new_steering;
    fx_front = new_fx_front;
    s.vy = vy;
    s.steering = steering;
    if (change < 1e-12) break;
  }
  if (grip != SteadyStateLimit::kNone) {
    s.limit = grip;
    return s;
  }
  // Traction control and ABS keep each axle's longitudinal force within traction_margin of the
  // room its lateral force leaves on the friction circle (sim/vehicle_model.cc).
  const double mu_front = p.friction * s.front_normal, mu_rear = p.friction * s.rear_normal;
  if (s.rear_longitudinal > p.traction_margin * Room(mu_rear, s.rear_lateral)) {
    s.limit = SteadyStateLimit::kRearTraction;
  } else if (-s.rear_longitudinal > p.traction_margin * Room(mu_rear, s.rear_lateral)) {
    s.limit = SteadyStateLimit::kRearBrake;
  } else if (-s.front_longitudinal > p.traction_margin * Room(mu_front, s.front_lateral)) {
    s.limit = SteadyStateLimit::kFrontBrake;
  } else if (std::abs(s.steering) > p.max_steering_angle) {
    s.limit = SteadyStateLimit::kSteering;
  } else if (powertrain) {
    const double total = s.front_longitudinal + s.rear_longitudinal;
    if (total >= 0.0) {
      // The drive force request is capped by the force, the power and the governor.
      // (The model's powertrain sees the body's forward speed.)
      const double governor = std::clamp(p.max_speed - s.vx, 0.0, 1.0);
      const double drive =
          std::min(p.max_drive_force, p.max_power / std::max(s.vx, 1.0)) * governor;
      if (total > drive) s.limit = SteadyStateLimit::kPowertrain;
    } else {
      const double share = p.brake_front_share;
      const double brake = -s.front_longitudinal / std::max(share, 1e-12);
      const double request = share > 0.0 ? brake : -s.rear_longitudinal;
      if (request > p.max_brake_force) s.limit = SteadyStateLimit::kPowertrain;
    }
  }
  return s;
}

// The largest x in [lo, hi] with holds(x), given holds(lo) and a single switch (bisection).
template <typename F>
double LargestHolding(double lo, double hi, F&& holds) {
  if (holds(hi)) return hi;
  for (int i = 0; i < 64 && hi - lo > 1e-6; ++i) {
    const double mid = 0.5 * (lo + hi);
    (holds(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

SteadyState SolveSteadyState(const VehicleParams& params, const SteadyStateQuery& query) {
  return Solve(params, query, /*powertrain=*/true);
}

double MaxSteadyLateral(const VehicleParams& p, double speed, double bank) {
  // Tires only: whether the powertrain can pay for the drag at this speed is the longitudinal
  // side of the envelope.
  const auto holds = [&](double lateral) {
    return Solve(p, {.speed = speed, .lateral = lateral, .bank = bank}, false).Feasible();
  };
  if (!holds(0.0)) return 0.0;
  const double aero = 0.5 * p.air_density * speed * speed * (p.downforce_front + p.downforce_rear);
  const double bound = 2.0 * (p.friction * (kGravity + aero / p.mass) + kGravity) + 1.0;
  return LargestHolding(0.0, bound, holds);
}

LongitudinalRange SteadyLongitudinalRange(const VehicleParams& p, double speed, double bank,
                                          double lateral, bool include_powertrain) {
  const auto holds = [&](double longitudinal) {
    return Solve(p,
                 {.speed = speed, .lateral = lateral, .longitudinal = longitudinal, .bank = bank},
                 include_powertrain)
        .Feasible();
  };
  constexpr double kBound = 40.0;  // m/s², beyond any tire and brake of a road or race car
  // The feasible accelerations are one interval; find a point inside it first.
  double inside = 0.0;
  if (!holds(inside)) {
    bool found = false;
    for (double a = -1.0; a >= -kBound; a -= 1.0) {
      if (holds(a)) {
        inside = a;
        found = true;
        break;
      }
    }
    if (!found) return {1.0, 0.0};
  }
  const double max = LargestHolding(inside, kBound, holds);
  const double min = -LargestHolding(-inside, kBound, [&](double a) { return holds(-a); });
  return {min, max};
}

GgvEnvelope ComputeGgvEnvelope(const VehicleParams& p, const GgvGrid& grid) {
  GgvEnvelope e;
  for (double v = 0.0; v < p.max_speed - 1e-9; v += grid.speed_step) e.speeds.push_back(v);
  e.speeds.push_back(p.max_speed);
  e.banks = grid.banks;
  e.lateral_ratios = grid.lateral_ratios;
  for (double speed : e.speeds) {
    const double v = std::max(speed, 1.0);
    for (double bank : e.banks) {
      const double lateral = MaxSteadyLateral(p, v, bank);
      e.lateral_max.push_back(lateral);
      for (double ratio : e.lateral_ratios) {
        LongitudinalRange range = SteadyLongitudinalRange(p, v, bank, ratio * lateral);
        if (range.min > range.max) range = {0.0, 0.0};  // not even rolling holds it: no room
        e.accel_min.push_back(range.min);
        e.accel_max.push_back(range.max);
        // At the limit itself the bisection's point is feasible to 1e-6 m/s²; where a solve
        // still stops short, its last steering is the nearest the model has.
        e.steering.push_back(SolveSteadyState(p, {v, ratio * lateral, 0.0, bank}).steering);
      }
    }
  }
  return e;
}

}  // namespace slipstream
