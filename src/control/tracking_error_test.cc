#include "control/tracking_error.h"

#include <gtest/gtest.h>

namespace slipstream {
namespace {

msgs::Trajectory Straight() {
  msgs::Trajectory t;
  for (int i = 0; i < 30; ++i) t.points.push_back({double(i), 0.0, 0.0, 0.0, 10.0 + i, 0.0});
  return t;
}

TEST(TrackingErrorTest, SignedDistanceLeftPositiveAndTheSpeedAtTheFootPoint) {
  const msgs::Trajectory t = Straight();
  TrackingError e = TrackingErrorOf(t, {3.25, 1.5});
  EXPECT_DOUBLE_EQ(e.lateral, 1.5);
  EXPECT_DOUBLE_EQ(e.planned_speed, 13.25);
  e = TrackingErrorOf(t, {7.5, -0.4});
  EXPECT_DOUBLE_EQ(e.lateral, -0.4);
  EXPECT_DOUBLE_EQ(e.planned_speed, 17.5);
}

TEST(TrackingErrorTest, PlannedHeadingInterpolatesAcrossTheAngleWrap) {
  // Two points heading just either side of ±π: the foot point a quarter of the way along heads
  // 0.05 rad past the first, wrapped, not the long way round through 0.
  msgs::Trajectory t;
  t.points.push_back({0.0, 0.0, 3.1, 0.0, 10.0, 0.0});
  t.points.push_back({-4.0, 0.0, -3.1, 0.0, 10.0, 0.0});
  const double expected = 3.1 + 0.25 * (2.0 * 3.14159265358979323846 - 6.2);
  EXPECT_NEAR(TrackingErrorOf(t, {-1.0, 0.0}).planned_yaw, expected, 1e-12);
  EXPECT_DOUBLE_EQ(TrackingErrorOf(Straight(), {3.25, 1.5}).planned_yaw, 0.0);
}

TEST(TrackingErrorTest, LooksAtTheFirstTwentySegmentsOnly) {
  // Beyond point 20 the car's foot point is clamped to the end of segment 19.
  const TrackingError e = TrackingErrorOf(Straight(), {25.0, 0.0});
  EXPECT_DOUBLE_EQ(e.planned_speed, 30.0);
}

TEST(TrackingErrorTest, DegenerateTrajectories) {
  msgs::Trajectory t;
  EXPECT_EQ(TrackingErrorOf(t, {1.0, 1.0}).planned_speed, 0.0);
  t.points.push_back({0.0, 0.0, 0.0, 0.0, 12.0, 0.0});
  EXPECT_EQ(TrackingErrorOf(t, {1.0, 1.0}).planned_speed, 12.0);
  EXPECT_EQ(TrackingErrorOf(t, {1.0, 1.0}).lateral, 0.0);
}

}  // namespace
}  // namespace slipstream
