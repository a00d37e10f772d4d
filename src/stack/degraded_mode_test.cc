#include "stack/degraded_mode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace slipstream {
namespace {

TEST(DeadReckonTest, StraightAtConstantSpeed) {
  msgs::Odometry o;
  o.stamp = 1.0;
  o.yaw = std::numbers::pi / 2;  // north
  o.linear_x = 20.0;
  const msgs::Odometry r = DeadReckon(o, 0.0, 1.5);
  EXPECT_DOUBLE_EQ(r.stamp, 1.5);
  EXPECT_NEAR(r.x, 0.0, 1e-9);
  EXPECT_NEAR(r.y, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.linear_x, 20.0);
}

TEST(DeadReckonTest, ConstantYawRateFollowsTheCircle) {
  // 40 m/s on a 200 m radius for a quarter turn: the arc's end is (R, R) from a start heading east
  // at the origin, turning left.
  msgs::Odometry o;
  o.linear_x = 40.0;
  o.angular_z = 40.0 / 200.0;
  const double quarter = (std::numbers::pi / 2) / o.angular_z;
  const msgs::Odometry r = DeadReckon(o, 0.0, quarter);
  EXPECT_NEAR(r.x, 200.0, 0.01);
  EXPECT_NEAR(r.y, 200.0, 0.01);
  EXPECT_NEAR(r.yaw, std::numbers::pi / 2, 1e-12);
}

TEST(DeadReckonTest, BrakingStopsAndDoesNotReverse) {
  msgs::Odometry o;
  o.linear_x = 4.0;
  const msgs::Odometry r = DeadReckon(o, -2.0, 5.0);  // stops after 2 s and 4 m
  EXPECT_DOUBLE_EQ(r.linear_x, 0.0);
  EXPECT_NEAR(r.x, 4.0, 0.01);
}

TEST(DeadReckonTest, NoTimeNoChange) {
  msgs::Odometry o;
  o.stamp = 3.0;
  o.x = 7.0;
  o.linear_x = 10.0;
  EXPECT_DOUBLE_EQ(DeadReckon(o, 1.0, 3.0).x, 7.0);
  EXPECT_DOUBLE_EQ(DeadReckon(o, 1.0, 2.0).x, 7.0);  // not backwards either
}

TEST(DeadReckonTest, AStampFarAheadStillReturns) {
  msgs::Odometry o;
  o.linear_x = 10.0;
  const msgs::Odometry r = DeadReckon(o, 0.0, 1e12);  // 10⁴ steps of 10⁸ s, not 10¹⁴ of 10 ms
  EXPECT_DOUBLE_EQ(r.stamp, 1e12);
  EXPECT_NEAR(r.x, 1e13, 1e3);
  EXPECT_EQ(DeadReckon(o, 0.0, std::numeric_limits<double>::infinity()).x, 0.0);
}

TEST(IsFiniteTest, AnyNonFiniteFieldFails) {
  msgs::Odometry o;
  EXPECT_TRUE(IsFinite(o));
  o.yaw = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(IsFinite(o));
  o.yaw = 0.0;
  o.linear_y = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(IsFinite(o));
}

TEST(DegradedModeParamsTest, ValidateNamesTheField) {
  EXPECT_EQ(Validate(DegradedModeParams{}), "");
  DegradedModeParams p;
  p.odometry_gate = 0.0;
  EXPECT_EQ(Validate(p).rfind("odometry_gate:", 0), 0u);
  p = {};
  p.nonfinite_brake = 1.0;
  EXPECT_EQ(Validate(p).rfind("nonfinite_brake:", 0), 0u);
  p = {};
  p.max_scan_age = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Validate(p).rfind("max_scan_age:", 0), 0u);
}

}  // namespace
}  // namespace slipstream
