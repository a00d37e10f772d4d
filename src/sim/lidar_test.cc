#include "sim/lidar.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/angles.h"
#include "track/test_tracks.h"

namespace slipstream {
namespace {

// A big flat circle, 20 m each side, optionally banked.
Track Circle(double banking = 0.0) {
  return fixtures::CircleTrack({.radius = 500.0, .width = 20.0, .points = 360, .banking = banking});
}

LidarConfig ThreeChannels() {
  LidarConfig c = LidarPreset("competition");
  c.channel_elevations_deg = {-10.0, 0.0, 5.0};
  c.measurements_per_rotation = 720;
  return c;
}

// The car on the circle at angle 0, heading +y (counter-clockwise).
LidarPose PoseAtStart() {
  LidarPose pose;
  pose.position = {500.0, 0.0, 0.0};
  pose.yaw = kPi / 2;
  return pose;
}

TEST(Lidar, FlatGroundAtTheClosedFormRange) {
  const Track track = Circle();
  LidarSimulator lidar(track, ThreeChannels(),
                       {.outer_wall_height = 0.0, .inner_wall_height = 0.0});
  const LidarScan scan = lidar.Scan(0.0, PoseAtStart(), {}, 1);
  const double h = lidar.config().mount.z;
  int ring0 = 0;
  for (std::size_t i = 0; i < scan.cloud.points.size(); ++i) {
    const auto& p = scan.cloud.points[i];
    if (p.ring != 0) continue;
    ++ring0;
    // Ground 0.71 m below the sensor, hit at -10°: range h / sin 10°.
    EXPECT_NEAR(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), h / std::sin(DegToRad(10.0)), 2e-3);
    EXPECT_NEAR(p.z, -h, 2e-3);
    EXPECT_EQ(scan.truth[i].kind, PointTruth::Kind::kRoad);
  }
  EXPECT_EQ(ring0, 720);  // every downward ray hits
}

TEST(Lidar, BoxAtAKnownDistance) {
  const Track track = Circle();
  LidarSimulator lidar(track, ThreeChannels(),
                       {.outer_wall_height = 0.0, .inner_wall_height = 0.0});
  // A car 30 m ahead along the tangent (+y), a circle of 500 m curves 0.9 m over 30 m: place it on
  // the straight ray instead.
  LidarCar car;
  car.position = {500.0, 30.0, 0.0};
  car.yaw = kPi / 2;
  car.id = 7;
  const LidarScan scan = lidar.Scan(0.0, PoseAtStart(), {car}, 1);
  bool found = false;
  for (std::size_t i = 0; i < scan.cloud.points.size(); ++i) {
    const auto& p = scan.cloud.points[i];
    if (p.ring == 1 && std::abs(std::atan2(p.y, p.x)) < 1e-6) {
      // Azimuth 0, elevation 0: the rear face at 30 - 2.45 m from base_link, the sensor 1.31 m
      // ahead.
      EXPECT_NEAR(p.x, 30.0 - 2.45 - lidar.config().mount.x, 1e-3);
      EXPECT_EQ(scan.truth[i].kind, PointTruth::Kind::kCar);
      EXPECT_EQ(scan.truth[i].car_id, 7);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(Lidar, CarHiddenBehindAnotherGetsNoPoints) {
  const Track track = Circle();
  LidarSimulator lidar(track, ThreeChannels());
  LidarCar front, hidden;
  front.position = {500.0, 15.0, 0.0};
  front.yaw = kPi / 2;
  front.id = 1;
  hidden = front;
  hidden.position = {500.0, 25.0, 0.0};
  hidden.id = 2;
  const LidarScan with_both = lidar.Scan(0.0, PoseAtStart(), {front, hidden}, 1);
  const LidarScan alone = lidar.Scan(0.0, PoseAtStart(), {hidden}, 1);
  int hidden_points = 0, alone_points = 0;
  for (const auto& t : with_both.truth) hidden_points += t.car_id == 2;
  for (const auto& t : alone.truth) alone_points += t.car_id == 2;
  EXPECT_EQ(hidden_points, 0);
  EXPECT_GT(alone_points, 10);
}

TEST(Lidar, BankingIsVisibleToALevelSensor) {
  const double bank = -0.1;  // counter-clockwise: the outside (right) is higher
  const Track track = Circle(bank);
  LidarConfig config = LidarPreset("competition");
  LidarSimulator lidar(track, config, {.outer_wall_height = 0.0, .inner_wall_height = 0.0});
  LidarPose pose = PoseAtStart();
  pose.position.z = track.SurfaceHeight(0.0, 0.0);
  const LidarScan scan = lidar.Scan(0.0, pose, {}, 1);
  // Road points beside the car: z rises toward the right (y < 0) by tan|bank| per metre.
  double sxy = 0, sxx = 0, sx = 0, sy = 0;
  int n = 0;
  for (std::size_t i = 0; i < scan.cloud.points.size(); ++i) {
    const auto& p = scan.cloud.points[i];
    if (scan.truth[i].kind != PointTruth::Kind::kRoad || std::abs(p.x) > 3.0) continue;
    sx += p.y;
    sy += p.z;
    sxx += p.y * p.y;
    sxy += p.y * p.z;
    ++n;
  }
  ASSERT_GT(n, 10);
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  EXPECT_NEAR(slope, std::tan(bank), 0.01);
}

TEST(Lidar, WallsAreSeenAndLabelled) {
  const Track track = Circle();
  LidarSimulator lidar(track, LidarPreset("competition"));
  const LidarScan scan = lidar.Scan(0.0, PoseAtStart(), {}, 1);
  int walls = 0;
  for (const auto& t : scan.truth) walls += t.kind == PointTruth::Kind::kWall;
  EXPECT_GT(walls, 20);
}

// A scan from the middle of a figure eight's crossing: each pass's walls stop where they would
// stand on the other pass's road, so no wall point lies on either road there.
TEST(Lidar, ABridgeHasNoWallsAcrossTheOtherPass) {
  const Track track = fixtures::FigureEightTrack({});
  ASSERT_EQ(track.crossings().size(), 1u);
  const TrackCrossing& c = track.crossings()[0];
  for (const double pass : {c.s_first, c.s_second}) {
    LidarPose pose;
    pose.position = {c.point.x, c.point.y, 1.0};
    pose.yaw = track.Heading(pass);
    const LidarConfig config = LidarPreset("competition");
    LidarSimulator lidar(track, config);
    const LidarScan scan = lidar.Scan(0.0, pose, {}, 1);
    int walls = 0, on_a_road = 0;
    for (std::size_t i = 0; i < scan.truth.size(); ++i) {
      if (scan.truth[i].kind != PointTruth::Kind::kWall) continue;
      ++walls;
      const auto& p = scan.cloud.points[i];
      const Vec2 forward = UnitFromAngle(pose.yaw);
      // Points are in the sensor frame, mounted ahead of base_link (level, not yawed).
      const Vec2 p_map =
          c.point + forward * (config.mount.x + p.x) + LeftNormal(forward) * (config.mount.y + p.y);
      for (const double at : {c.s_first, c.s_second}) {
        const FrenetPoint f = track.ToFrenet(p_map, at);
        // 20 cm inside either road's limits, within the crossing.
        if (std::abs(PeriodicDifference(f.s, at, track.Length())) < c.radius &&
            std::abs(f.d) < track.WidthLeft(f.s) - 0.2) {
          ++on_a_road;
        }
      }
    }
    EXPECT_GT(walls, 20);  // the walls further along are still there
    EXPECT_EQ(on_a_road, 0);
  }
}

TEST(Lidar, DeterministicForASeedAndNoisyAcrossSeeds) {
  const Track track = Circle();
  LidarConfig config = LidarPreset("competition");
  config.range_noise = 0.05;
  config.dropout = 0.1;
  LidarSimulator lidar(track, config);
  const LidarScan a = lidar.Scan(0.0, PoseAtStart(), {}, 5);
  const LidarScan b = lidar.Scan(0.0, PoseAtStart(), {}, 5);
  const LidarScan c = lidar.Scan(0.0, PoseAtStart(), {}, 6);
  ASSERT_EQ(a.cloud.points.size(), b.cloud.points.size());
  for (std::size_t i = 0; i < a.cloud.points.size(); ++i)
    EXPECT_EQ(a.cloud.points[i].x, b.cloud.points[i].x);
  EXPECT_NE(a.cloud.points.size(), 0u);
  EXPECT_LT(a.cloud.points.size(), static_cast<std::size_t>(a.rays));  // dropout
  bool differs = a.cloud.points.size() != c.cloud.points.size();
  for (std::size_t i = 0; !differs && i < a.cloud.points.size(); ++i)
    differs = a.cloud.points[i].x != c.cloud.points[i].x;
  EXPECT_TRUE(differs);
}

TEST(Lidar, PresetsMatchTheirDatasheets) {
  EXPECT_EQ(LidarPreset("competition").RaysPerScan(), 5760);
  EXPECT_EQ(LidarPreset("vlp32").NumChannels(), 32);
  EXPECT_EQ(LidarPreset("os128").RaysPerScan(), 128 * 2048);
  for (const auto& name : LidarPresetNames()) EXPECT_EQ(Validate(LidarPreset(name)), "") << name;
  EXPECT_NEAR(LidarPreset("competition").channel_elevations_deg.front(), -10.0, 1e-12);
  EXPECT_NEAR(LidarPreset("competition").channel_elevations_deg.back(), 10.0, 1e-12);
}

TEST(Lidar, MotionDistortionShiftsLaterColumns) {
  const Track track = Circle();
  LidarConfig config = ThreeChannels();
  LidarSimulator compensated(track, config, {.outer_wall_height = 0.0, .inner_wall_height = 0.0});
  config.motion_distortion = true;
  LidarSimulator distorted(track, config, {.outer_wall_height = 0.0, .inner_wall_height = 0.0});
  LidarPose pose = PoseAtStart();
  pose.speed = 40.0;
  const LidarScan a = compensated.Scan(0.0, pose, {}, 1);
  const LidarScan b = distorted.Scan(0.0, pose, {}, 1);
  ASSERT_EQ(a.cloud.points.size(), b.cloud.points.size());
  // Each ground point of a later column is where the car had driven to when it fired: shifted
  // forward by speed × time in the frame of the scan's start.
  for (std::size_t i = 0; i < a.cloud.points.size(); i += 97) {
    if (a.cloud.points[i].ring != 0) continue;
    const double t = b.cloud.points[i].time;
    EXPECT_NEAR(b.cloud.points[i].x - a.cloud.points[i].x, 40.0 * t, 0.02) << i;
    EXPECT_NEAR(b.cloud.points[i].y, a.cloud.points[i].y, 0.02) << i;
  }
  EXPECT_GT(b.cloud.points.back().time, 0.099f);
}

}  // namespace
}  // namespace slipstream
