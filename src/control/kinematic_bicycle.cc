#include "control/kinematic_bicycle.h"

#include <cmath>

namespace slipstream {

BicycleState Derivative(const BicycleState& s, const BicycleInput& u, const BicycleParams& p) {
  return {s.speed * std::cos(s.yaw), s.speed * std::sin(s.yaw),
          s.speed * std::tan(u.steering) / p.wheelbase, u.acceleration};
}

BicycleState Step(const BicycleState& s, const BicycleInput& u, const BicycleParams& p, double dt) {
  const double omega = s.speed * std::tan(u.steering) / p.wheelbase;
  const double heading = s.yaw + 0.5 * dt * omega;
  const double distance = (s.speed + 0.5 * u.acceleration * dt) * dt;
  return {s.x + distance * std::cos(heading), s.y + distance * std::sin(heading),
          s.yaw + dt * omega, s.speed + dt * u.acceleration};
}

BicycleLinearization Linearize(const BicycleState& s, const BicycleInput& u, const BicycleParams& p,
                               double dt) {
  const double t = std::tan(u.steering), sec2 = 1.0 + t * t;
  const double omega = s.speed * t / p.wheelbase;
  const double heading = s.yaw + 0.5 * dt * omega;
  const double c = std::cos(heading), sn = std::sin(heading);
  const double distance = (s.speed + 0.5 * u.acceleration * dt) * dt;
  // Derivatives of the midpoint heading by v and δ, and of the distance by v and a.
  const double dheading_dv = 0.5 * dt * t / p.wheelbase;
  const double dheading_ddelta = 0.5 * dt * s.speed * sec2 / p.wheelbase;
  BicycleLinearization l;
  l.a.setIdentity();
  l.a(0, 2) = -distance * sn;
  l.a(0, 3) = dt * c - distance * sn * dheading_dv;
  l.a(1, 2) = distance * c;
  l.a(1, 3) = dt * sn + distance * c * dheading_dv;
  l.a(2, 3) = dt * t / p.wheelbase;
  l.b.setZero();
  l.b(0, 0) = 0.5 * dt * dt * c;
  l.b(0, 1) = -distance * sn * dheading_ddelta;
  l.b(1, 0) = 0.5 * dt * dt * sn;
  l.b(1, 1) = distance * c * dheading_ddelta;
  l.b(2, 1) = dt * s.speed * sec2 / p.wheelbase;
  l.b(3, 0) = dt;
  const BicycleState next = Step(s, u, p, dt);
  l.next << next.x, next.y, next.yaw, next.speed;
  return l;
}

}  // namespace slipstream
