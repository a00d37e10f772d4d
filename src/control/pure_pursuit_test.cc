#include "control/pure_pursuit.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slipstream {
namespace {

msgs::Trajectory Straight(double y, double speed) {
  msgs::Trajectory t;
  for (int i = 0; i < 100; ++i) t.points.push_back({double(i), y, 0.0, 0.0, speed, 0.0});
  return t;
}

TEST(PurePursuitTest, SteersTowardTheLineByTheGeometry) {
  PurePursuitParams p;
  PurePursuitState state;
  msgs::Odometry o;
  o.linear_x = 10.0;  // lookahead max(10, 7) = 10 m
  const msgs::ControlCommand c = PurePursuit(o, Straight(2.0, 10.0), p, state);
  // The target is the first point ≥ 10 m away: (10, 2) at distance √104; α = atan2(2, 10).
  const double distance = std::hypot(10.0, 2.0);
  const double alpha = std::atan2(2.0, 10.0);
  EXPECT_NEAR(c.steering_angle, std::atan(2.0 * p.wheelbase * std::sin(alpha) / distance), 1e-12);
  EXPECT_NEAR(c.acceleration, 0.0, 1e-12);
}

TEST(PurePursuitTest, PiSpeedLoopAccumulatesTheError) {
  PurePursuitParams p;
  PurePursuitState state;
  msgs::Odometry o;
  o.linear_x = 20.0;
  const msgs::Trajectory t = Straight(0.0, 22.0);
  o.stamp = 0.0;
  const double first = PurePursuit(o, t, p, state).acceleration;
  EXPECT_NEAR(first, p.speed_gain * 2.0, 1e-12);
  o.stamp = 1.0;
  const double second = PurePursuit(o, t, p, state).acceleration;
  EXPECT_NEAR(second, p.speed_gain * 2.0 + p.integral_gain * 2.0, 1e-12);
  EXPECT_EQ(PurePursuit(o, msgs::Trajectory{}, p, state).acceleration, p.min_acceleration);
}

}  // namespace
}  // namespace slipstream
