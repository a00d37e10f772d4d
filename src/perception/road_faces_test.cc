#include "perception/road_faces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace slipstream {
namespace {

// One laser sweeping a flat road from a sensor `height` over it at `elevation_deg` below the
// horizon, one return per column at 1 deg steps; `face` columns hit a vertical face at `face_x`
// (m ahead) instead, `face_z` over the road.
struct Scan {
  std::vector<Vec3> points;
  std::vector<std::uint16_t> rings;
  std::vector<std::uint32_t> columns;
};

Scan RoadRing(int columns, double road_range, std::vector<int> face_columns, double face_range,
              std::vector<int> missing = {}) {
  Scan scan;
  for (int c = 0; c < columns; ++c) {
    scan.columns.push_back(static_cast<std::uint32_t>(scan.points.size()));
    bool skip = false;
    for (int m : missing) skip = skip || m == c;
    if (skip) continue;
    bool on_face = false;
    for (int f : face_columns) on_face = on_face || f == c;
    const double r = on_face ? face_range : road_range;
    const double azimuth = (c - columns / 2) * M_PI / 180.0;
    // 0.8 deg below the horizon: a 0.71 m mount meets the road about 51 m out.
    const double el = -0.8 * M_PI / 180.0;
    scan.points.push_back({r * std::cos(el) * std::cos(azimuth),
                           r * std::cos(el) * std::sin(azimuth), r * std::sin(el)});
    scan.rings.push_back(3);
  }
  scan.columns.push_back(static_cast<std::uint32_t>(scan.points.size()));
  return scan;
}

std::vector<int> Flags(const Scan& scan, const RoadFaceParams& params) {
  RoadFaceFinder finder(params);
  const auto& f = finder.Find(scan.points, scan.rings, scan.columns);
  return {f.begin(), f.end()};
}

TEST(RoadFacesTest, ACarsBottomNearerThanTheRoadBesideItIsAFace) {
  // A car 47 m out on a ring that meets the road at 51 m: three columns 8 % nearer.
  const Scan scan = RoadRing(20, 51.0, {9, 10, 11}, 47.0);
  const std::vector<int> flags = Flags(scan, {.min_step = 0.05});
  for (int c = 0; c < 20; ++c)
    EXPECT_EQ(flags[static_cast<std::size_t>(c)], c >= 9 && c <= 11) << c;
}

TEST(RoadFacesTest, TheRoadAloneHasNoFace) {
  const Scan scan = RoadRing(20, 51.0, {}, 0.0);
  for (int f : Flags(scan, {.min_step = 0.05})) EXPECT_EQ(f, 0);
}

TEST(RoadFacesTest, AStepSmallerThanMinStepIsNoFace) {
  const Scan scan = RoadRing(20, 51.0, {9, 10}, 49.0);  // 4 % nearer
  for (int f : Flags(scan, {.min_step = 0.05})) EXPECT_EQ(f, 0);
  const std::vector<int> loose = Flags(scan, {.min_step = 0.03});
  EXPECT_EQ(loose[9], 1);
  EXPECT_EQ(loose[10], 1);
}

TEST(RoadFacesTest, NearerByLessThanMinGapIsNoFace) {
  // The lowest laser 1.7 m to the road: 3 cm of range noise is a 5 % step there.
  const Scan scan = RoadRing(20, 1.70, {9}, 1.60);
  for (int f : Flags(scan, {.min_step = 0.05})) EXPECT_EQ(f, 0);
  EXPECT_EQ(Flags(scan, {.min_step = 0.05, .min_gap = 0.05})[9], 1);
}

TEST(RoadFacesTest, AMissingReturnBesideTheRunIsNoEvidence) {
  // Column 8 returned nothing: the run 9–11 has the road on one side only.
  const Scan scan = RoadRing(20, 51.0, {9, 10, 11}, 47.0, {8});
  for (int f : Flags(scan, {.min_step = 0.05})) EXPECT_EQ(f, 0);
}

TEST(RoadFacesTest, ARunAtTheEdgeOfTheScanIsNoFace) {
  const Scan scan = RoadRing(20, 51.0, {0, 1, 2}, 47.0);
  for (int f : Flags(scan, {.min_step = 0.05})) EXPECT_EQ(f, 0);
}

TEST(RoadFacesTest, ARunWiderThanACarIsAWallNotAFace) {
  // Nine columns at 47 m span about 6.6 m, more than the 6.5 m default.
  const Scan scan = RoadRing(30, 51.0, {10, 11, 12, 13, 14, 15, 16, 17, 18}, 47.0);
  for (int f : Flags(scan, {.min_step = 0.05})) EXPECT_EQ(f, 0);
  const std::vector<int> wide = Flags(scan, {.min_step = 0.05, .max_width = 8.0});
  EXPECT_EQ(wide[14], 1);
}

TEST(RoadFacesTest, OffFindsNothingAndNonFinitePointsAreNeverFaces) {
  Scan scan = RoadRing(20, 51.0, {9, 10, 11}, 47.0);
  for (int f : Flags(scan, {.min_step = 0.0})) EXPECT_EQ(f, 0);
  scan.points[10].x = NAN;
  const std::vector<int> flags = Flags(scan, {.min_step = 0.05});
  EXPECT_EQ(flags[10], 0);
  // The NaN breaks the run: 9 and 11 each have the road on one side only.
  EXPECT_EQ(flags[9], 0);
  EXPECT_EQ(flags[11], 0);
}

TEST(RoadFacesTest, ValidateNamesTheField) {
  EXPECT_EQ(Validate(RoadFaceParams{}), "");
  EXPECT_NE(Validate(RoadFaceParams{.min_step = -0.1}).find("min_step"), std::string::npos);
  EXPECT_NE(Validate(RoadFaceParams{.min_step = NAN}).find("min_step"), std::string::npos);
  EXPECT_NE(Validate(RoadFaceParams{.min_gap = -1.0}).find("min_gap"), std::string::npos);
  EXPECT_NE(Validate(RoadFaceParams{.max_width = 0.0}).find("max_width"), std::string::npos);
}

}  // namespace
}  // namespace slipstream
