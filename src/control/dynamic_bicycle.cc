#include "control/dynamic_bicycle.h"

#include <algorithm>
#include <cmath>

namespace slipstream {
namespace {

struct Stiffness {
  double front = 0.0, rear = 0.0;  // N/rad
};

Stiffness CorneringStiffness(double speed, const DynamicBicycleParams& p) {
  const double l = p.Wheelbase();
  const double v2 = speed * speed;
  const double fz_front = p.mass * p.gravity * p.cg_to_rear_axle / l + p.downforce_front * v2;
  const double fz_rear = p.mass * p.gravity * p.cg_to_front_axle / l + p.downforce_rear * v2;
  return {p.front_stiffness_per_load * fz_front, p.rear_stiffness_per_load * fz_rear};
}

// The derivative and its Jacobians at one point.
struct Flow {
  DynamicVector f;
  Eigen::Matrix<double, 6, 6> jx;
  Eigen::Matrix<double, 6, 2> ju;
};

Flow Evaluate(const DynamicVector& s, const BicycleInput& u, const DynamicBicycleParams& p) {
  const double yaw = s[2], v = s[3], uy = s[4], r = s[5];
  const double lf = p.cg_to_front_axle, lr = p.cg_to_rear_axle, l = p.Wheelbase();
  const bool floored = v < p.min_speed;
  const double ve = floored ? p.min_speed : v;
  const Stiffness c = CorneringStiffness(ve, p);
  const double alpha_f = u.steering - (uy + l * r) / ve;
  const double alpha_r = -uy / ve;
  const double fyf = c.front * alpha_f, fyr = c.rear * alpha_r;
  const double vy_cg_dot = (fyf + fyr) / p.mass - v * r;
  const double r_dot = (lf * fyf - lr * fyr) / p.yaw_inertia;
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Flow out;
  out.f << v * cy - uy * sy, v * sy + uy * cy, r, u.acceleration, vy_cg_dot - lr * r_dot, r_dot;

  // Partial derivatives of the slip angles by (v, u_y, r) and δ.
  const double daf_dv = floored ? 0.0 : (uy + l * r) / (v * v);
  const double dar_dv = floored ? 0.0 : uy / (v * v);
  const double daf_duy = -1.0 / ve, daf_dr = -l / ve, dar_duy = -1.0 / ve;
  const auto forces = [&](double daf, double dar, double& dvy, double& dr) {
    const double dfyf = c.front * daf, dfyr = c.rear * dar;
    dr = (lf * dfyf - lr * dfyr) / p.yaw_inertia;
    dvy = (dfyf + dfyr) / p.mass;
  };
  out.jx.setZero();
  out.jx(0, 2) = -v * sy - uy * cy;
  out.jx(0, 3) = cy;
  out.jx(0, 4) = -sy;
  out.jx(1, 2) = v * cy - uy * sy;
  out.jx(1, 3) = sy;
  out.jx(1, 4) = cy;
  out.jx(2, 5) = 1.0;
  double dvy = 0.0, dr = 0.0;
  forces(daf_dv, dar_dv, dvy, dr);  // by v (and the −v r term)
  out.jx(5, 3) = dr;
  out.jx(4, 3) = dvy - r - lr * dr;
  forces(daf_duy, dar_duy, dvy, dr);  // by u_y
  out.jx(5, 4) = dr;
  out.jx(4, 4) = dvy - lr * dr;
  forces(daf_dr, 0.0, dvy, dr);  // by r (and the −v r term)
  out.jx(5, 5) = dr;
  out.jx(4, 5) = dvy - v - lr * dr;
  out.ju.setZero();
  out.ju(3, 0) = 1.0;
  forces(1.0, 0.0, dvy, dr);  // by δ
  out.ju(5, 1) = dr;
  out.ju(4, 1) = dvy - lr * dr;
  return out;
}

}  // namespace

DynamicVector DynamicDerivative(const DynamicVector& state, const BicycleInput& input,
                                const DynamicBicycleParams& params) {
  return Evaluate(state, input, params).f;
}

DynamicSteadyState SteadyCornering(double speed, double curvature, const DynamicBicycleParams& p) {
  // With r = v κ: the axle forces that turn the car without yawing it up (l_f F_yf = l_r F_yr,
  // F_yf + F_yr = m v r), then the slip angles that make them.
  const double lf = p.cg_to_front_axle, lr = p.cg_to_rear_axle, l = p.Wheelbase();
  const double ve = std::max(speed, p.min_speed);
  const Stiffness c = CorneringStiffness(ve, p);
  DynamicSteadyState out;
  out.yaw_rate = speed * curvature;
  const double lateral_force = p.mass * speed * out.yaw_rate;
  const double fyf = lateral_force * lr / l, fyr = lateral_force * lf / l;
  out.lateral_velocity = -fyr / c.rear * ve;  // α_r = −u_y / v
  out.steering = fyf / c.front + (out.lateral_velocity + l * out.yaw_rate) / ve;
  return out;
}

DynamicLinearization LinearizeDynamic(const DynamicVector& state, const BicycleInput& input,
                                      const DynamicBicycleParams& params, double dt) {
  // Two half steps, the second linearized where the first ends: A = A₂A₁, B = A₂B₁ + B₂.
  const auto half_step = [&](const DynamicVector& x, double h) {
    const Flow flow = Evaluate(x, input, params);
    const Eigen::Matrix<double, 6, 6> j_half = flow.jx * (0.5 * h);
    DynamicLinearization l;
    l.a = Eigen::Matrix<double, 6, 6>::Identity() + h * (flow.jx + j_half * flow.jx);
    l.b = h * (flow.ju + j_half * flow.ju);
    l.next = x + h * (flow.f + j_half * flow.f);
    return l;
  };
  const DynamicLinearization first = half_step(state, 0.5 * dt);
  const DynamicLinearization second = half_step(first.next, 0.5 * dt);
  DynamicLinearization out;
  out.a.noalias() = second.a * first.a;
  out.b.noalias() = second.a * first.b;
  out.b += second.b;
  out.next = second.next;
  return out;
}

}  // namespace slipstream
