#include "control/kinematic_bicycle.h"

#include <cmath>

namespace slipstream {

BicycleState Derivative(const BicycleState& s, const BicycleInput& u, const BicycleParams& p) {
  return {s.speed * std::cos(s.yaw), s.speed * std::sin(s.yaw),
          s.speed * std::tan(u.steering) / p.wheelbase, u.acceleration};
}

BicycleLinearization Linearize(const BicycleState& s, const BicycleInput& u,
                               const BicycleParams& p, double dt) {
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  const double t = std::tan(u.steering), sec2 = 1.0 + t * t;
  BicycleLinearization l;
  l.a.setIdentity();
  l.a(0, 2) = -dt * s.speed * sn;
  l.a(0, 3) = dt * c;
  l.a(1, 2) = dt * s.speed * c;
  l.a(1, 3) = dt * sn;
  l.a(2, 3) = dt * t / p.wheelbase;
  l.b.setZero();
  l.b(2, 1) = dt * s.speed * sec2 / p.wheelbase;
  l.b(3, 0) = dt;
  const BicycleState d = Derivative(s, u, p);
  l.next << s.x + dt * d.x, s.y + dt * d.y, s.yaw + dt * d.yaw, s.speed + dt * d.speed;
  return l;
}

}  // namespace slipstream
