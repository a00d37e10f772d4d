#include "perception/map_ground.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/angles.h"
#include "perception/ray_ground_classifier.h"
#include "track/test_tracks.h"
#include "track/track_builder.h"

namespace slipstream {
namespace {

double Dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// A counter-clockwise circle banked as IMS's turns (−9.2°: the left, inner, edge lower).
class MapGroundTest : public ::testing::Test {
 protected:
  MapGroundTest()
      : track_(fixtures::CircleTrack({.radius = 200.0, .width = 10.0, .banking = -0.16})),
        grid_(track_, 0.5, 0.5) {}

  // The ego on the centerline at s, heading along the track.
  RoadFrame FrameAt(double s) const {
    const Vec2 p = track_.ToMap(s, 0.0);
    return BaseOnRoad(track_, {p.x, p.y, track_.Heading(s)}, {s, 0.0});
  }

  Track track_;
  RoadSurfaceGrid grid_;
};

TEST_F(MapGroundTest, TheCarStandsOnTheBankedSurface) {
  const RoadFrame f = FrameAt(300.0);
  EXPECT_NEAR(Dot(f.up, f.up), 1.0, 1e-12);
  EXPECT_NEAR(Dot(f.forward, f.forward), 1.0, 1e-12);
  EXPECT_NEAR(Dot(f.left, f.left), 1.0, 1e-12);
  EXPECT_NEAR(Dot(f.up, f.forward), 0.0, 1e-12);
  EXPECT_NEAR(Dot(f.up, f.left), 0.0, 1e-12);
  // Rolled by the banking: the up axis leans to the right (outside), |tilt| = 0.16 rad.
  EXPECT_NEAR(std::acos(f.up.z), 0.16, 1e-9);
  // A point on the surface 6 m to the left in the car's frame is on the road's surface there.
  const Vec3 p = f.ToMap({0.0, 6.0, 0.0});
  const FrenetPoint q = track_.ToFrenet(p.xy());
  EXPECT_NEAR(p.z, track_.SurfaceHeight(q.s, q.d), 0.01);
}

TEST_F(MapGroundTest, RoadBesideAndAheadOnTheBankingIsGroundACarIsNot) {
  const RoadFrame f = FrameAt(300.0);
  // Road to either side and 60 m ahead (the car's tangent plane leaves the banked circle by a few
  // centimetres there), a car's side 0.5 m up, a point below the surface (range noise).
  const std::vector<Vec3> points_base = {
      {30.0, 4.0, 0.0}, {30.0, -4.0, 0.0}, {60.0, 0.0, 0.05}, {20.0, 0.0, 0.5}, {20.0, 0.0, -0.3}};
  std::vector<std::uint8_t> is_ground(points_base.size(), 7);
  EXPECT_EQ(ClassifyMapGround(points_base, f, grid_, {}, is_ground), points_base.size());
  EXPECT_EQ(is_ground, (std::vector<std::uint8_t>{1, 1, 1, 0, 1}));
}

// An oval whose straights are flat and whose turns are banked as IMS's: from the straight, the
// outside of the turn ahead rises out of the ray filter's global cone; the map knows it is road.
TEST(MapGround, TheBankedTurnAheadOfAFlatStraightIsGroundWhereTheRayFilterSeesAnObstacle) {
  CenterlineSource source;
  source.name = "banked oval";
  const double l = 300.0, r = 100.0;
  const auto add = [&](Vec2 p, double banking) {
    source.points.push_back(p);
    source.banking.push_back(banking);
  };
  for (double x = -l; x < l; x += 2) add({x, -r}, 0.0);
  for (int k = 0; k < 90; ++k)
    add({l + r * std::sin(kPi * k / 90), -r * std::cos(kPi * k / 90)}, -0.16);
  for (double x = l; x > -l; x -= 2) add({x, r}, 0.0);
  for (int k = 0; k < 90; ++k)
    add({-l - r * std::sin(kPi * k / 90), r * std::cos(kPi * k / 90)}, -0.16);
  source.width_left.assign(source.points.size(), 8.0);
  source.width_right.assign(source.points.size(), 8.0);
  const Track track = BuildTrack(source, {.centerline_tolerance = 0.0});
  const RoadSurfaceGrid grid(track);
  // The ego 30 m before the turn, level, heading +x; the turn's outside (d = −7) 30 m into it.
  const double s_ego = 2 * l - 30.0, s_point = 2 * l + 30.0;
  const Vec2 ego = track.ToMap(s_ego, 0.0);
  const RoadFrame frame = BaseOnRoad(track, {ego.x, ego.y, 0.0}, {s_ego, 0.0});
  const Vec2 q = track.ToMap(s_point, -7.0);
  const Vec3 p_base{q.x - ego.x, q.y - ego.y, track.SurfaceHeight(s_point, -7.0)};
  ASSERT_GT(p_base.z, 1.0);  // above the car's ground plane
  std::vector<std::uint8_t> is_ground(1, 0);
  ASSERT_EQ(ClassifyMapGround(std::vector<Vec3>{p_base}, frame, grid, {}, is_ground), 1u);
  EXPECT_EQ(is_ground[0], 1);
  // The ray filter on the same point in the sensor frame (mount 1.31 m ahead, 0.71 m up).
  const std::vector<Vec3> p_sensor = {{p_base.x - 1.31, p_base.y + 0.022, p_base.z - 0.7095}};
  RayGroundClassifier ray(RayGroundParams{});
  std::vector<std::uint8_t> ray_ground;
  ray.Classify(p_sensor, ray_ground);
  EXPECT_EQ(ray_ground[0], 0);
}

TEST_F(MapGroundTest, PointsOffTheMapKeepTheFallbackLabel) {
  const RoadFrame f = FrameAt(300.0);
  const std::vector<Vec3> points_base = {{10.0, 30.0, 0.0}, {10.0, -30.0, 2.0}, {NAN, 0.0, 0.0}};
  std::vector<std::uint8_t> is_ground = {1, 0, 1};
  EXPECT_EQ(ClassifyMapGround(points_base, f, grid_, {}, is_ground), 0u);
  EXPECT_EQ(is_ground, (std::vector<std::uint8_t>{1, 0, 1}));
}

TEST_F(MapGroundTest, TheToleranceIsTheHeightAboveTheSurface) {
  const RoadFrame f = FrameAt(100.0);
  const std::vector<Vec3> points_base = {{10.0, 0.0, 0.15}, {10.0, 0.0, 0.25}};
  std::vector<std::uint8_t> is_ground(2, 0);
  MapGroundParams params;
  params.tolerance = 0.2;
  ClassifyMapGround(points_base, f, grid_, params, is_ground);
  EXPECT_EQ(is_ground, (std::vector<std::uint8_t>{1, 0}));
  params.tolerance = 0.3;
  ClassifyMapGround(points_base, f, grid_, params, is_ground);
  EXPECT_EQ(is_ground, (std::vector<std::uint8_t>{1, 1}));
}

TEST(MapGroundParams, ValidateNamesTheField) {
  MapGroundParams p;
  EXPECT_EQ(Validate(p), "");
  p.tolerance = 0.0;
  EXPECT_EQ(Validate(p), "tolerance: must be in (0, 2] m");
  p = {};
  p.cell = NAN;
  EXPECT_EQ(Validate(p), "cell: must be in [0.05, 5] m");
  p = {};
  p.margin = -1.0;
  EXPECT_EQ(Validate(p), "margin: must be in [0, 20] m");
}

}  // namespace
}  // namespace slipstream
