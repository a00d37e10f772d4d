#include "geometry/polyline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace slipstream {
namespace {

const std::vector<Vec2> kSquare = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};

TEST(Polyline, SquareHasNoSelfIntersection) { EXPECT_FALSE(FindSelfIntersection(kSquare)); }

TEST(Polyline, FigureEightCrossesItself) {
  const std::vector<Vec2> eight = {{0, 0}, {10, 10}, {10, 0}, {0, 10}};
  const auto crossing = FindSelfIntersection(eight);
  ASSERT_TRUE(crossing);
  EXPECT_NEAR(crossing->point.x, 5.0, 1e-12);
  EXPECT_NEAR(crossing->point.y, 5.0, 1e-12);
}

// A lemniscate of Gerono sampled finely crosses itself once, at the origin, between the two
// lobes; found once although the crossing segments share several grid cells.
TEST(Polyline, ListsEveryCrossingOnce) {
  std::vector<Vec2> lemniscate;
  constexpr int kPoints = 401;  // odd: no sample lands exactly on the crossing
  for (int k = 0; k < kPoints; ++k) {
    const double t = 2.0 * 3.14159265358979323846 * k / kPoints;
    lemniscate.push_back({100.0 * std::cos(t), 100.0 * std::sin(t) * std::cos(t)});
  }
  const std::vector<SegmentCrossing> once = FindSelfIntersections(lemniscate);
  ASSERT_EQ(once.size(), 1u);
  EXPECT_NEAR(once[0].point.x, 0.0, 1e-3);  // the chords pass beside the curve's crossing
  EXPECT_NEAR(once[0].point.y, 0.0, 1e-3);
  EXPECT_LT(once[0].first, once[0].second);
  // Two overlapping squares: their edges cross twice, listed in (first, second) order.
  const std::vector<Vec2> shifted = {{5, 5}, {15, 5}, {15, 15}, {5, 15}};
  const std::vector<SegmentCrossing> four = FindIntersections(kSquare, shifted);
  ASSERT_EQ(four.size(), 2u);
  EXPECT_TRUE(std::is_sorted(four.begin(), four.end(), [](const auto& a, const auto& b) {
    return std::pair(a.first, a.second) < std::pair(b.first, b.second);
  }));
  EXPECT_TRUE(FindSelfIntersections(kSquare).empty());
}

TEST(Polyline, FindsCrossingBetweenTwoPolylines) {
  const std::vector<Vec2> inner = {{2, 2}, {8, 2}, {8, 8}, {2, 8}};
  EXPECT_FALSE(FindIntersection(kSquare, inner));
  const std::vector<Vec2> poking = {{2, 2}, {12, 2}, {8, 8}, {2, 8}};
  EXPECT_TRUE(FindIntersection(kSquare, poking));
}

TEST(Polyline, PointInPolygonAndArea) {
  EXPECT_TRUE(PointInPolygon({5, 5}, kSquare));
  EXPECT_FALSE(PointInPolygon({11, 5}, kSquare));
  EXPECT_DOUBLE_EQ(SignedDoubleArea(kSquare), 200.0);
  EXPECT_DOUBLE_EQ(ClosedLength(kSquare), 40.0);
}

TEST(Polyline, SegmentTouchCounts) {
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 0}, {1, 0}, {1, 5}));
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {2, 0}, {1, 0.1}, {1, 5}));
}

}  // namespace
}  // namespace slipstream
