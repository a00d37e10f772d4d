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

// Distance from p to the segment [a, b].
double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp(Dot(p - a, ab) / Dot(ab, ab), 0.0, 1.0);
  return Norm(p - (a + ab * t));
}

// Every reported crossing point lies on both of its segments, also where the segments overlap
// collinearly: there the square's first point (0, 0) is not on the other polygon's edge, and the
// point must be one that is (the fuzzer found tracks whose crossing lay beyond both passes).
TEST(Polyline, CrossingPointsLieOnBothSegments) {
  const std::vector<Vec2> overlapping = {{5, 0}, {15, 0}, {15, -3}, {5, -3}};
  const std::vector<SegmentCrossing> found = FindIntersections(kSquare, overlapping);
  ASSERT_FALSE(found.empty());
  bool collinear = false;
  for (const SegmentCrossing& c : found) {
    const Vec2 &a0 = kSquare[c.first], &a1 = kSquare[(c.first + 1) % kSquare.size()];
    const Vec2 &b0 = overlapping[c.second], &b1 = overlapping[(c.second + 1) % overlapping.size()];
    EXPECT_LT(SegmentDistance(c.point, a0, a1), 1e-12) << c.first << " " << c.second;
    EXPECT_LT(SegmentDistance(c.point, b0, b1), 1e-12) << c.first << " " << c.second;
    collinear = collinear || (c.first == 0 && c.second == 0);
  }
  EXPECT_TRUE(collinear);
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
