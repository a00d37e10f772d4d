#include "perception/object_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/angles.h"
#include "track/test_tracks.h"

namespace slipstream {
namespace {

// Points every 0.1 m along the faces of a box (centre, yaw, size) that a sensor at `sensor`
// sees: the faces whose outward normal points toward it.
std::vector<Vec2> VisibleFaces(const Vec2& center, double yaw, double length, double width,
                               const Vec2& sensor) {
  const Vec2 f{std::cos(yaw), std::sin(yaw)}, l{-f.y, f.x};
  std::vector<Vec2> points;
  const auto face = [&](const Vec2& mid, const Vec2& along, double size, const Vec2& normal) {
    const Vec2 to_sensor = sensor - mid;
    if (to_sensor.x * normal.x + to_sensor.y * normal.y <= 0.0) return;
    for (double t = -0.5 * size; t <= 0.5 * size + 1e-9; t += 0.1)
      points.push_back(mid + t * along);
  };
  face(center - 0.5 * length * f, l, width, -1.0 * f);  // rear
  face(center + 0.5 * length * f, l, width, f);         // front
  face(center - 0.5 * width * l, f, length, -1.0 * l);  // right
  face(center + 0.5 * width * l, f, length, l);         // left
  return points;
}

TEST(FitLShape, RecoversABoxSeenOnTwoFaces) {
  const Vec2 center{30.0, -6.0};
  const double yaw = 0.1;
  const std::vector<Vec2> points = VisibleFaces(center, yaw, 4.9, 1.9, {0.0, 0.0});
  const BoxFit fit = FitLShape(points, 0.05, {0.0, 0.0}, {});
  EXPECT_NEAR(fit.heading, yaw, DegToRad(1.0));
  EXPECT_NEAR(fit.center.x, center.x, 0.1);
  EXPECT_NEAR(fit.center.y, center.y, 0.1);
  EXPECT_NEAR(fit.length, 4.9, 0.1);
  EXPECT_NEAR(fit.width, 1.9, 0.1);
  EXPECT_NEAR(fit.seen_length, 4.9, 0.15);
}

TEST(FitLShape, ACarSeenFromBehindGetsThePriorLengthAwayFromTheSensor) {
  const Vec2 center{40.0, 0.0};
  const std::vector<Vec2> points = VisibleFaces(center, 0.0, 4.9, 1.9, {0.0, 0.0});
  ASSERT_FALSE(points.empty());
  for (const Vec2& p : points) ASSERT_NEAR(p.x, 40.0 - 2.45, 1e-9);  // the rear face only
  const BoxFit fit = FitLShape(points, 0.0, {0.0, 0.0}, {});
  EXPECT_NEAR(fit.seen_length, 0.0, 1e-6);
  EXPECT_NEAR(fit.length, 4.9, 1e-9);
  EXPECT_NEAR(fit.heading, 0.0, 1e-9);
  // The rear face is where the points are; the box grows forward from it.
  EXPECT_NEAR(fit.center.x, center.x, 1e-6);
  EXPECT_NEAR(fit.center.y, center.y, 0.06);
  // Seen from ahead (the sensor beyond it), the same face grows the other way.
  const BoxFit ahead = FitLShape(points, 0.0, {100.0, 0.0}, {});
  EXPECT_NEAR(ahead.center.x, 40.0 - 2.45 - 2.45, 1e-6);
}

class ObjectDetectorTest : public ::testing::Test {
 protected:
  ObjectDetectorTest()
      : track_(fixtures::CircleTrack({.radius = 300.0, .width = 10.0})), road_(track_) {}

  // The ego on the centerline at s = 0, heading along the track; points given in the map frame
  // are taken to its base frame.
  RoadFrame Frame() const {
    const Vec2 p = track_.ToMap(0.0, 0.0);
    return BaseOnRoad(track_, {p.x, p.y, track_.Heading(0.0)}, {0.0, 0.0});
  }
  Vec3 ToBase(const RoadFrame& f, const Vec3& p_map) const {
    const Vec3 r{p_map.x - f.origin.x, p_map.y - f.origin.y, p_map.z - f.origin.z};
    return {r.x * f.forward.x + r.y * f.forward.y + r.z * f.forward.z,
            r.x * f.left.x + r.y * f.left.y + r.z * f.left.z,
            r.x * f.up.x + r.y * f.up.y + r.z * f.up.z};
  }

  Track track_;
  RoadSurfaceGrid road_;
};

TEST_F(ObjectDetectorTest, FindsTheCarAndDropsWallsDebrisAndRoad) {
  const RoadFrame frame = Frame();
  std::vector<Vec3> points;
  std::vector<std::uint8_t> ground;
  const auto add = [&](const Vec2& xy, double z, bool is_ground) {
    points.push_back(ToBase(frame, {xy.x, xy.y, z}));
    ground.push_back(is_ground ? 1 : 0);
  };
  // Road, labelled ground.
  for (double s = 5.0; s < 60.0; s += 1.0) add(track_.ToMap(s, 2.0), 0.0, true);
  // A car 30 m ahead in the right lane, along the track: its visible faces from 0.2 to 1.0 m up.
  const double s_car = 30.0, d_car = -3.0;
  const Vec2 car = track_.ToMap(s_car, d_car);
  const double yaw = track_.Heading(s_car);
  for (const Vec2& p : VisibleFaces(car, yaw, 4.9, 1.9, frame.origin.xy())) {
    for (double z = 0.2; z <= 1.0; z += 0.2) add(p, z, false);
  }
  // A wall beyond the left limit (off the map's road), debris on the road (0.1 m high), and a
  // long barrier on the road (12 m, as a wall the track's edge runs along).
  for (double s = 10.0; s < 40.0; s += 0.2) add(track_.ToMap(s, 12.0), 0.5, false);
  for (double k = 0.0; k < 0.5; k += 0.1) add(track_.ToMap(20.0 + k, 1.0), 0.1, false);
  for (double s = 45.0; s < 57.0; s += 0.1) add(track_.ToMap(s, 9.5), 0.6, false);

  ObjectDetector detector(track_, road_, {});
  const std::vector<Detection>& found = detector.Detect(points, ground, frame, 0.0);
  ASSERT_EQ(found.size(), 1u);
  const Detection& d = found[0];
  EXPECT_NEAR(d.box.center.x, car.x, 0.15);
  EXPECT_NEAR(d.box.center.y, car.y, 0.15);
  EXPECT_NEAR(d.s, s_car, 0.15);
  EXPECT_NEAR(d.d, d_car, 0.15);
  EXPECT_NEAR(d.box.heading, yaw, DegToRad(1.5));
  EXPECT_NEAR(d.top, 1.0, 1e-6);
  EXPECT_NEAR(d.box.length, 4.9, 0.15);
  EXPECT_NEAR(d.box.width, 1.9, 0.15);
}

// The ray-ground filter labels banked road as non-ground: those points, within min_height of the
// map's surface, neither make a detection of their own nor join (and stretch) a car's cluster.
TEST_F(ObjectDetectorTest, RoadPointsTheGroundLabellingMissedAreNotClustered) {
  const RoadFrame frame = Frame();
  std::vector<Vec3> points;
  std::vector<std::uint8_t> ground;
  const auto add = [&](const Vec2& xy, double z) {
    points.push_back(ToBase(frame, {xy.x, xy.y, z}));
    ground.push_back(0);
  };
  // A sheet of road 0.05 m over the surface every 0.3 m from s = 10 to 50 m across the lanes,
  // all labelled non-ground, and a car at s = 30 m standing in it.
  for (double s = 10.0; s < 50.0; s += 0.3)
    for (double d = -4.5; d <= 4.5; d += 0.3) add(track_.ToMap(s, d), 0.05);
  const Vec2 car = track_.ToMap(30.0, 0.0);
  for (const Vec2& p : VisibleFaces(car, track_.Heading(30.0), 4.9, 1.9, frame.origin.xy()))
    for (double z = 0.3; z <= 1.0; z += 0.2) add(p, z);
  ObjectDetector detector(track_, road_, {});
  const std::vector<Detection>& found = detector.Detect(points, ground, frame, 0.0);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].s, 30.0, 0.15);
  EXPECT_NEAR(found[0].d, 0.0, 0.15);
  EXPECT_NEAR(found[0].box.length, 4.9, 0.15);
  // Without the height rule the road joins the car into one cluster far beyond a car's size.
  DetectorParams all;
  all.min_height = 0.0;
  all.min_top = 0.0;
  ObjectDetector unfiltered(track_, road_, all);
  EXPECT_TRUE(unfiltered.Detect(points, ground, frame, 0.0).empty());
}

// A car 50 m ahead that the lowest laser hits 0.07 m up (within min_height of the road, under
// min_top): three returns across its rear face. Flagged as faces (RoadFaceFinder) they make a
// detection; unflagged they are road.
TEST_F(ObjectDetectorTest, FacePointsAreClusteredWhateverTheirHeight) {
  const RoadFrame frame = Frame();
  const auto at = [&](double d, double z) {
    const Vec2 p = track_.ToMap(50.0, d);
    return ToBase(frame, {p.x, p.y, z});
  };
  const std::vector<Vec3> points = {at(-0.8, 0.07), at(0.0, 0.07), at(0.8, 0.07)};
  const std::vector<std::uint8_t> ground(points.size(), 0), faces(points.size(), 1);
  ObjectDetector detector(track_, road_, {});
  EXPECT_TRUE(detector.Detect(points, ground, frame, 0.0).empty());
  const std::vector<Detection>& found = detector.Detect(points, ground, frame, 0.0, {}, faces);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].points, 3);
  // The rear face is at s = 50; the box grows away from the sensor to the prior size.
  EXPECT_NEAR(found[0].s, 50.0 + 0.5 * DetectorParams{}.prior_length, 0.1);
  EXPECT_NEAR(found[0].d, 0.0, 0.5 * (DetectorParams{}.prior_width - 1.6) + 0.01);
  // A cluster of points above min_height but under min_top is debris, unless one is a face.
  const std::vector<Vec3> low = {at(-0.8, 0.12), at(0.0, 0.07), at(0.8, 0.12)};
  EXPECT_TRUE(detector.Detect(low, ground, frame, 0.0).empty());
  const std::vector<std::uint8_t> one = {0, 1, 0};
  EXPECT_EQ(detector.Detect(low, ground, frame, 0.0, {}, one).size(), 1u);
}

TEST_F(ObjectDetectorTest, AnEmptyOrAllGroundScanHasNoDetections) {
  ObjectDetector detector(track_, road_, {});
  EXPECT_TRUE(detector.Detect({}, {}, Frame(), 0.0).empty());
  const std::vector<Vec3> points = {{10.0, 0.0, 0.5}, {10.1, 0.0, 0.5}, {10.2, 0.0, 0.5}};
  const std::vector<std::uint8_t> ground = {1, 1, 1};
  EXPECT_TRUE(detector.Detect(points, ground, Frame(), 0.0).empty());
}

TEST(DetectorParams, ValidateNamesTheField) {
  DetectorParams p;
  EXPECT_EQ(Validate(p), "");
  p.cluster.tolerance = 0.0;
  EXPECT_EQ(Validate(p), "cluster_tolerance: must be in (0, 5] m");
  p = {};
  p.max_top = 0.1;
  EXPECT_EQ(Validate(p), "min_top, max_top: need min_height <= min_top < max_top");
  p = {};
  p.min_height = 0.5;
  EXPECT_EQ(Validate(p), "min_top, max_top: need min_height <= min_top < max_top");
  p = {};
  p.min_height = NAN;
  EXPECT_EQ(Validate(p), "min_height: must be in [0, 1] m");
  p = {};
  p.prior_length = 9.0;
  EXPECT_EQ(Validate(p), "prior_length: must be in (0, max_length]");
  p = {};
  p.heading_step_deg = NAN;
  EXPECT_EQ(Validate(p), "heading_step_deg: must be in (0, 10]");
}

}  // namespace
}  // namespace slipstream
