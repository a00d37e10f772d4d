#include "control/dynamic_bicycle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slipstream {
namespace {

DynamicVector State(double yaw, double v, double uy, double r) {
  DynamicVector s;
  s << 10.0, -4.0, yaw, v, uy, r;
  return s;
}

TEST(DynamicBicycleTest, JacobiansMatchFiniteDifferences) {
  const DynamicBicycleParams p;
  const double dt = 0.1;
  for (const DynamicVector& s : {State(0.3, 40.0, -0.8, 0.15), State(-2.0, 25.0, 0.4, -0.1)}) {
    const BicycleInput u{1.5, 0.02};
    const DynamicLinearization l = LinearizeDynamic(s, u, p, dt);
    // The linearization is of `next` as a function of (x, u): central differences of it. A and B
    // leave out the O(h²) change of J_x along the step (and the second half step is linearized
    // where the first ends), so they agree to that order, not to rounding.
    for (int j = 0; j < 6; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(s[j]));
      DynamicVector plus = s, minus = s;
      plus[j] += h;
      minus[j] -= h;
      const DynamicVector d =
          (LinearizeDynamic(plus, u, p, dt).next - LinearizeDynamic(minus, u, p, dt).next) /
          (2.0 * h);
      // The Jacobian of the Taylor step itself contains second derivatives the A of the
      // expansion leaves out (O(dt²) terms of J_x's own change): agreement to that order.
      EXPECT_LT((d - l.a.col(j)).lpNorm<Eigen::Infinity>(), 0.02) << "state " << j;
    }
    for (int j = 0; j < 2; ++j) {
      const double h = 1e-7;
      BicycleInput plus = u, minus = u;
      (j == 0 ? plus.acceleration : plus.steering) += h;
      (j == 0 ? minus.acceleration : minus.steering) -= h;
      const DynamicVector d =
          (LinearizeDynamic(s, plus, p, dt).next - LinearizeDynamic(s, minus, p, dt).next) /
          (2.0 * h);
      EXPECT_LT((d - l.b.col(j)).lpNorm<Eigen::Infinity>(), 1e-3 * (1.0 + l.b.col(j).norm()))
          << "input " << j;
    }
  }
}

TEST(DynamicBicycleTest, SteadyCorneringHoldsItself) {
  const DynamicBicycleParams p;
  const double v = 40.0, kappa = 1.0 / 250.0;
  const DynamicSteadyState ss = SteadyCornering(v, kappa, p);
  EXPECT_DOUBLE_EQ(ss.yaw_rate, v * kappa);
  const DynamicVector d =
      DynamicDerivative(State(0.0, v, ss.lateral_velocity, ss.yaw_rate), {0.0, ss.steering}, p);
  EXPECT_NEAR(d[4], 0.0, 1e-9);  // no lateral acceleration in the body frame beyond v r
  EXPECT_NEAR(d[5], 0.0, 1e-9);  // no yaw acceleration
  // Equal stiffness per unit load puts the front and rear slip in the ratio of their load and
  // downforce shares: close to the kinematic L κ, and the rear axle slides outward (u_y < 0 in a
  // left turn).
  EXPECT_NEAR(ss.steering, std::atan(p.Wheelbase() * kappa), 0.004);
  EXPECT_LT(ss.lateral_velocity, 0.0);
}

TEST(DynamicBicycleTest, StepFollowsTheFlow) {
  // The Taylor step against RK4 with 100 substeps of the same derivative.
  const DynamicBicycleParams p;
  const BicycleInput u{-2.0, 0.03};
  DynamicVector s = State(0.5, 35.0, -0.5, 0.12);
  const DynamicVector next = LinearizeDynamic(s, u, p, 0.1).next;
  const double h = 0.001;
  for (int i = 0; i < 100; ++i) {
    const DynamicVector k1 = DynamicDerivative(s, u, p);
    const DynamicVector k2 = DynamicDerivative(s + 0.5 * h * k1, u, p);
    const DynamicVector k3 = DynamicDerivative(s + 0.5 * h * k2, u, p);
    const DynamicVector k4 = DynamicDerivative(s + h * k3, u, p);
    s += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  EXPECT_LT((next.head<2>() - s.head<2>()).norm(), 0.02);  // m
  EXPECT_NEAR(next[2], s[2], 1e-3);                        // rad
  EXPECT_NEAR(next[4], s[4], 0.05);                        // m/s
  EXPECT_NEAR(next[5], s[5], 0.01);                        // rad/s
}

}  // namespace
}  // namespace slipstream
