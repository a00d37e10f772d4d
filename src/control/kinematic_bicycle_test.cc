#include "control/kinematic_bicycle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slipstream {
namespace {

BicycleVector Vec(const BicycleState& s) { return BicycleVector(s.x, s.y, s.yaw, s.speed); }

TEST(KinematicBicycleTest, LinearizationMatchesFiniteDifferencesOfTheStep) {
  const BicycleParams p;
  const BicycleState s{3.0, -2.0, 0.7, 38.0};
  const BicycleInput u{1.5, 0.03};
  const double dt = 0.1, h = 1e-6;
  const BicycleLinearization l = Linearize(s, u, p, dt);
  EXPECT_LT((l.next - Vec(Step(s, u, p, dt))).norm(), 1e-12);
  for (int j = 0; j < 4; ++j) {
    BicycleState plus = s, minus = s;
    double* fp[4] = {&plus.x, &plus.y, &plus.yaw, &plus.speed};
    double* fm[4] = {&minus.x, &minus.y, &minus.yaw, &minus.speed};
    *fp[j] += h;
    *fm[j] -= h;
    const BicycleVector column = (Vec(Step(plus, u, p, dt)) - Vec(Step(minus, u, p, dt))) / (2 * h);
    EXPECT_LT((column - l.a.col(j)).norm(), 1e-6) << "state " << j;
  }
  for (int j = 0; j < 2; ++j) {
    BicycleInput plus = u, minus = u;
    (j == 0 ? plus.acceleration : plus.steering) += h;
    (j == 0 ? minus.acceleration : minus.steering) -= h;
    const BicycleVector column = (Vec(Step(s, plus, p, dt)) - Vec(Step(s, minus, p, dt))) / (2 * h);
    EXPECT_LT((column - l.b.col(j)).norm(), 1e-6) << "input " << j;
  }
}

TEST(KinematicBicycleTest, SteadyTurnStaysOnItsCircle) {
  // Constant speed and steering: a circle of radius L / tan δ. The midpoint step keeps the car on
  // it to second order; explicit Euler would drift out by v² dt² κ / 2 per step.
  const BicycleParams p;
  const double delta = 0.012, radius = p.wheelbase / std::tan(delta);
  BicycleState s{0.0, -radius, 0.0, 40.0};  // circle centred at the origin
  for (int i = 0; i < 200; ++i) s = Step(s, {0.0, delta}, p, 0.1);
  EXPECT_NEAR(std::hypot(s.x, s.y), radius, 0.02);
  const BicycleState d = Derivative({0, 0, 0, 40.0}, {0.0, delta}, p);
  EXPECT_NEAR(d.yaw, 40.0 / radius, 1e-12);
}

}  // namespace
}  // namespace slipstream
