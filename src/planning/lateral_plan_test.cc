#include "planning/lateral_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planning/test_line_table.h"

namespace slipstream {
namespace {

TEST(LateralPlanTest, ATransitionStartsWhereTheCarIsAndEndsOnItsLine) {
  const LineTable table = fixtures::StraightLineTable();
  // From the outer lane, mid-move: offset −4, drifting left at 0.02 m/m and bending.
  const LateralSample from{-4.0, 0.02, 1e-4};
  const LateralPlan plan = MakeTransition(table, 100.0, from, EgoLane::kInner, 150.0, 0);
  const LateralSample start = PlanOffsetAt(plan, table, 100.0);
  EXPECT_NEAR(start.d, from.d, 1e-9);
  EXPECT_NEAR(start.d1, from.d1, 1e-9);
  EXPECT_NEAR(start.d2, from.d2, 1e-9);
  // q(L) = q'(L) = q''(L) = 0, just before the end (the plan is the line itself after it).
  const LateralSample end = PlanOffsetAt(plan, table, 250.0 - 1e-6);
  EXPECT_NEAR(end.d, 4.5, 1e-6);
  EXPECT_NEAR(end.d1, 0.0, 1e-6);
  EXPECT_NEAR(end.d2, 0.0, 1e-6);
  EXPECT_TRUE(InTransition(plan, table, 249.0));
  EXPECT_FALSE(InTransition(plan, table, 251.0));
  EXPECT_FALSE(InTransition(plan, table, 99.0));
  EXPECT_DOUBLE_EQ(PlanOffsetAt(plan, table, 400.0).d, 4.5);
  // Monotone: a lane change does not overshoot the target.
  double previous = -INFINITY;
  for (double s = 100.0; s <= 250.0; s += 1.0) {
    const double d = PlanOffsetAt(plan, table, s).d;
    EXPECT_GE(d, previous - 1e-9) << s;
    EXPECT_LE(d, 4.5 + 1e-9) << s;
    previous = d;
  }
}

TEST(LateralPlanTest, ATransitionAcrossTheStartLineWraps) {
  const LineTable table = fixtures::StraightLineTable();
  const LateralPlan plan =
      MakeTransition(table, 2950.0, {0.0, 0.0, 0.0}, EgoLane::kInner, 100.0, 0);
  EXPECT_TRUE(InTransition(plan, table, 10.0));
  EXPECT_NEAR(PlanOffsetAt(plan, table, 3000.0).d, PlanOffsetAt(plan, table, 0.0).d, 1e-12);
  EXPECT_GT(PlanOffsetAt(plan, table, 0.0).d, 0.5);  // halfway: 2.25 m
  EXPECT_LT(PlanOffsetAt(plan, table, 0.0).d, 4.0);
  EXPECT_DOUBLE_EQ(PlanOffsetAt(plan, table, 60.0).d, 4.5);
}

// The shortest transition for a lateral acceleration bends the path by exactly that much at its
// peak: v² max|q''| = a.
TEST(LateralPlanTest, TheShortestTransitionMeetsItsLateralAcceleration) {
  const LineTable table = fixtures::StraightLineTable();
  const double v = 45.0, a = 1.5, shift = 9.5;  // outer to inner
  const double length = MinTransitionLength(shift, v, a);
  const LateralPlan plan = MakeTransition(table, 0.0, {-5.0, 0.0, 0.0}, EgoLane::kInner, length, 0);
  double peak = 0.0;
  for (double s = 0.0; s < length; s += 0.25) {
    peak = std::max(peak, std::abs(PlanOffsetAt(plan, table, s).d2));
  }
  EXPECT_NEAR(v * v * peak, a, 0.01 * a);
}

TEST(LateralPlanTest, ATransitionIsDrivenNoFasterThanTheSlowerLineNorTheBendAllows) {
  const LineTable table = fixtures::StraightLineTable();
  // Optimized (48 m/s) to the outer lane (44 m/s), a short hard move: on it at most 44 m/s and
  // at most what the tires hold on the bend; after it the outer lane's 44.
  const LateralPlan plan = MakeTransition(table, 0.0, {1.0, 0.0, 0.0}, EgoLane::kOuter, 40.0,
                                          static_cast<std::uint8_t>(1U << 3));
  double lowest = INFINITY;
  for (double s = 0.0; s < 40.0; s += 1.0) {
    const double v = PlanSpeedAt(plan, table, s);
    EXPECT_LE(v, 44.0 + 1e-9);
    lowest = std::min(lowest, v);
  }
  // The bend of 6 m over 40 m peaks at 0.0217 1/m: ~15 m/s with μ 0.5 (and downforce).
  EXPECT_LT(lowest, 30.0);
  // That bend is the plan's curvature for the tires (on this straight, q'' itself), and there is
  // none after it.
  EXPECT_NEAR(PlanCurvatureAt(plan, table, 20.0 - 40.0 / (2.0 * std::sqrt(3.0))),
              -10.0 / std::sqrt(3.0) * 6.0 / (40.0 * 40.0), 1e-6);
  EXPECT_EQ(PlanCurvatureAt(plan, table, 41.0), 0.0);
  EXPECT_DOUBLE_EQ(PlanSpeedAt(plan, table, 41.0), 44.0);
  // A gentle move is held back by the slower line only.
  const LateralPlan gentle = MakeTransition(table, 0.0, {1.0, 0.0, 0.0}, EgoLane::kCenter, 400.0,
                                            static_cast<std::uint8_t>(1U << 3));
  EXPECT_DOUBLE_EQ(PlanSpeedAt(gentle, table, 200.0), 45.0);
}

}  // namespace
}  // namespace slipstream
