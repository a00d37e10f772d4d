#include "perception/ray_ground_classifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/angles.h"

namespace slipstream {
namespace {

constexpr double kHeight = 0.71;

RayGroundParams Params() {
  RayGroundParams p;
  p.sensor_height_m = kHeight;
  return p;
}

// A ring of ground points at radius r around the sensor, on a surface z(x, y) in the sensor frame.
template <class Surface>
void AddRing(std::vector<Vec3>& points, double r, Surface z, int count = 360) {
  for (int k = 0; k < count; ++k) {
    const double a = kTwoPi * k / count;
    const double x = r * std::cos(a), y = r * std::sin(a);
    points.push_back({x, y, z(x, y)});
  }
}

TEST(RayGround, FlatGroundIsGround) {
  std::vector<Vec3> points;
  for (double r = 4.0; r < 60.0; r *= 1.3)
    AddRing(points, r, [](double, double) { return -kHeight; });
  RayGroundClassifier classifier(Params());
  std::vector<std::uint8_t> ground;
  classifier.Classify(points, ground);
  for (std::size_t i = 0; i < points.size(); ++i) ASSERT_EQ(ground[i], 1) << i;
}

TEST(RayGround, GentleSlopeIsGroundUpToTheGlobalHeightAWallIsNot) {
  // Ground rising at 2.5° from 4 m ahead, then a 1 m wall at 20 m.
  std::vector<Vec3> points;
  const double grade = std::tan(DegToRad(2.5));
  for (double r = 4.0; r < 19.0; r += 1.5) points.push_back({r, 0.0, -kHeight + grade * (r - 4.0)});
  const std::size_t wall_first = points.size();
  for (double z = 0.0; z < 1.0; z += 0.2) points.push_back({20.0, 0.0, -kHeight + 0.6 + z});
  RayGroundClassifier classifier(Params());
  std::vector<std::uint8_t> ground;
  classifier.Classify(points, ground);
  for (std::size_t i = 0; i < wall_first; ++i) {
    // Ground while within max_global_height_thresh_m (0.3 m) of the sensor's ground plane; beyond
    // it even a gentle slope is not ground: the weakness the paper's z crop works around on
    // banking.
    const bool low = grade * (points[i].x - 4.0) <= 0.3;
    EXPECT_EQ(ground[i], low ? 1 : 0) << "slope point " << i;
  }
  for (std::size_t i = wall_first; i < points.size(); ++i)
    EXPECT_EQ(ground[i], 0) << "wall point " << i;
}

TEST(RayGround, CarOnABankedTurnIsNotGround) {
  // The sensor rolls with the banked road, so the road is flat in its frame; a car box 15 m ahead
  // to the left stands on it.
  std::vector<Vec3> points;
  for (double r = 4.0; r < 40.0; r *= 1.2)
    AddRing(
        points, r, [](double, double) { return -kHeight; }, 720);
  const std::size_t car_first = points.size();
  for (double y = 2.0; y <= 3.9; y += 0.2)
    for (double z = 0.1; z <= 1.0; z += 0.15) points.push_back({15.0, y, -kHeight + z});
  RayGroundClassifier classifier(Params());
  std::vector<std::uint8_t> ground;
  classifier.Classify(points, ground);
  int car_ground = 0;
  for (std::size_t i = car_first; i < points.size(); ++i) car_ground += ground[i];
  EXPECT_EQ(car_ground, 0);
  int road_ground = 0;
  for (std::size_t i = 0; i < car_first; ++i) road_ground += ground[i];
  EXPECT_GT(road_ground,
            static_cast<int>(
                0.97 * static_cast<double>(car_first)));  // only points in the car's shadow may go
}

TEST(RayGround, KnownRaysGiveTheSameLabelsAsBinning) {
  // Points in 360 columns of 8 (one per degree): passing the columns as rays must agree with the
  // binned path on flat ground with a box.
  std::vector<Vec3> points;
  std::vector<std::uint32_t> begin;
  for (int col = 0; col < 360; ++col) {
    begin.push_back(static_cast<std::uint32_t>(points.size()));
    const double a = DegToRad(col);
    for (int ch = 0; ch < 8; ++ch) {
      const double r = 4.0 + 5.0 * ch;
      const double z = (col > 10 && col < 20 && r > 20.0) ? -kHeight + 0.8 : -kHeight;
      points.push_back({r * std::cos(a), r * std::sin(a), z});
    }
  }
  begin.push_back(static_cast<std::uint32_t>(points.size()));
  RayGroundParams params = Params();
  params.azimuth_bins = 360;
  RayGroundClassifier classifier(params);
  std::vector<std::uint8_t> binned, rays;
  classifier.Classify(points, binned);
  classifier.ClassifyRays(points, begin, rays);
  EXPECT_EQ(binned, rays);
  int nonground = 0;
  for (auto g : rays) nonground += g == 0;
  EXPECT_EQ(nonground, 9 * 4);  // the raised points of columns 11..19, channels 4..7
}

TEST(RayGround, HighPointsAreNeverGround) {
  std::vector<Vec3> points = {{10.0, 0.0, -kHeight + 0.5}};  // 0.5 m over the plane: above 0.3
  RayGroundClassifier classifier(Params());
  std::vector<std::uint8_t> ground;
  classifier.Classify(points, ground);
  EXPECT_EQ(ground[0], 0);
}

TEST(RayGround, ParamsValidate) {
  RayGroundParams p;
  EXPECT_EQ(Validate(p), "");
  p.max_global_slope_deg = 95.0;
  EXPECT_EQ(Validate(p), "max_global_slope_deg: must be in (0, 90)");
}

}  // namespace
}  // namespace slipstream
