#include "planning/trajectory_publisher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/input_error.h"
#include "track/test_tracks.h"

namespace slipstream {
namespace {

LanePath OvalCenterline(const Track& track) {
  std::vector<Vec2> points;
  for (std::size_t k = 0; k < track.NumKnots(); ++k)
    points.push_back(track.ToMap(track.KnotS(k), 0));
  return MakeLanePath(track, "center", points, SpeedProfileParams{}, {.grip_scale = 1.0});
}

TEST(TrajectoryPublisherTest, PublishesTheLaneAheadWithItsSpeedProfile) {
  const Track track = fixtures::OvalTrack({});
  const LanePath lane = OvalCenterline(track);
  long hint = -1;
  const Vec2 ego = track.ToMap(100.0, 0.3);
  const msgs::Trajectory t = PublishTrajectory(lane, ego, 30.0, {}, {}, hint);
  ASSERT_EQ(t.points.size(), 160u);
  EXPECT_LT(std::hypot(t.points[0].x - ego.x, t.points[0].y - ego.y), 1.0);
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    EXPECT_NEAR(std::hypot(t.points[k].x - t.points[k - 1].x, t.points[k].y - t.points[k - 1].y),
                t.spacing, 0.01);
  }
  const std::size_t i = NearestPathIndex(lane, ego, -1);
  EXPECT_DOUBLE_EQ(t.points[10].speed, lane.points[i + 10].speed);
  // The hint follows the car.
  EXPECT_EQ(hint, static_cast<long>(i));
  const msgs::Trajectory later =
      PublishTrajectory(lane, track.ToMap(130.0, 0.0), 30.0, {}, {}, hint);
  EXPECT_NEAR(static_cast<double>(hint) - static_cast<double>(i), 30.0, 2.0);
  EXPECT_EQ(later.points.size(), 160u);
}

TEST(TrajectoryPublisherTest, SlowsBehindALeadCar) {
  const Track track = fixtures::OvalTrack({});
  const LanePath lane = OvalCenterline(track);
  long hint = -1;
  TrajectoryPublisherParams p;
  // A lead at 20 m/s, 20 m ahead, the ego at 40 m/s: the cap is
  // 20 + 0.5 (20 − 12 − 0.5 × 20) = 19 m/s, reached at no more than max_decel.
  const LeadVehicle lead{true, 20.0, 20.0};
  const msgs::Trajectory t = PublishTrajectory(lane, track.ToMap(0.0, 0.0), 40.0, lead, p, hint);
  EXPECT_NEAR(t.points.back().speed, 19.0, 1e-9);
  EXPECT_LE(t.points[0].speed, 40.0 + 1e-9);
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    const double v0 = t.points[k - 1].speed, v1 = t.points[k].speed;
    EXPECT_GE(v1 * v1, v0 * v0 - 2.0 * p.max_decel * t.spacing - 1e-6) << k;
  }
  // No lead: the profile.
  const msgs::Trajectory free = PublishTrajectory(lane, track.ToMap(0.0, 0.0), 40.0, {}, p, hint);
  EXPECT_GT(free.points.back().speed, 30.0);
}

TEST(TrajectoryPublisherTest, AShiftRampsAtTheLateralRateAndHolds) {
  const Track track = fixtures::OvalTrack({});
  const LanePath lane = OvalCenterline(track);
  long hint = -1, plain_hint = -1;
  const Vec2 ego = track.ToMap(100.0, 0.0);
  // From 0.2 m left at the ego to 1 m right, at 1.5 m/s and 30 m/s: 0.05 m per metre, reached
  // after 24 m.
  const PathShift shift{.at_ego = 0.2, .target = -1.0, .lateral_rate = 1.5};
  const msgs::Trajectory t = PublishTrajectory(lane, ego, 30.0, {}, {}, hint, shift);
  const msgs::Trajectory plain = PublishTrajectory(lane, ego, 30.0, {}, {}, plain_hint);
  ASSERT_EQ(t.points.size(), plain.points.size());
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    const double expected = std::max(-1.0, 0.2 - 0.05 * static_cast<double>(k));
    const FrenetPoint on_lane = track.ToFrenet({plain.points[k].x, plain.points[k].y});
    const double d = track.ToFrenet({t.points[k].x, t.points[k].y}, on_lane.s).d;
    EXPECT_NEAR(d - on_lane.d, expected, 1e-3) << k;  // the sampled lane is not the frame exactly
    // Heading: turned right by atan(0.05) on the ramp, the lane's after it; speeds unchanged.
    const double turn = expected > -1.0 + 1e-9 ? -std::atan(0.05) : 0.0;
    EXPECT_NEAR(t.points[k].yaw - plain.points[k].yaw, turn, 1e-12) << k;
    EXPECT_EQ(t.points[k].speed, plain.points[k].speed);
  }
}

TEST(TrajectoryPublisherTest, ALaneOffTheTrackIsAnInputError) {
  const Track track = fixtures::CircleTrack({.radius = 100.0, .width = 5.0});
  std::vector<Vec2> points;
  for (int k = 0; k < 90; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 90;
    points.push_back({110.0 * std::cos(a), 110.0 * std::sin(a)});
  }
  EXPECT_THROW(MakeLanePath(track, "wide", points, SpeedProfileParams{}), InputError);
  EXPECT_EQ(Validate(TrajectoryPublisherParams{.points = 1}), "points: must be 2..5000");
}

TEST(GapSpeedLimit, IsTheLeadsSpeedAtTheDesiredGap) {
  const TrajectoryPublisherParams p;  // 12 m + 0.5 s, gain 0.5 /s
  EXPECT_EQ(GapSpeedLimit({}, p), INFINITY);
  EXPECT_DOUBLE_EQ(GapSpeedLimit({true, 12.0 + 0.5 * 40.0, 40.0}, p), 40.0);
  EXPECT_DOUBLE_EQ(GapSpeedLimit({true, 22.0, 40.0}, p), 40.0 - 0.5 * 10.0);
  EXPECT_DOUBLE_EQ(GapSpeedLimit({true, 52.0, 40.0}, p), 40.0 + 0.5 * 20.0);
  EXPECT_EQ(GapSpeedLimit({true, 1.0, 2.0}, p), 0.0);
}

}  // namespace
}  // namespace slipstream
