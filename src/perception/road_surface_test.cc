#include "perception/road_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "track/builtin_tracks.h"
#include "track/test_tracks.h"

namespace slipstream {
namespace {

// The grid against the track's own surface at random points on the road.
void ExpectMatchesTheSurface(const Track& track, const RoadSurfaceGrid& grid, double tolerance) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const double s = track.Length() * unit(rng);
    const double d = -track.WidthRight(s) + (track.WidthLeft(s) + track.WidthRight(s)) * unit(rng);
    const Vec2 p = track.ToMap(s, d);
    const double h = grid.HeightAt(p.x, p.y);
    ASSERT_FALSE(std::isnan(h)) << "s " << s << " d " << d;
    worst = std::max(worst, std::abs(h - track.SurfaceHeight(s, d)));
  }
  EXPECT_LT(worst, tolerance);
}

TEST(RoadSurfaceGrid, FollowsABankedCircle) {
  const Track track = fixtures::CircleTrack({.radius = 100.0, .width = 10.0, .banking = -0.16});
  ExpectMatchesTheSurface(track, RoadSurfaceGrid(track, 0.5, 0.5), 0.01);
}

TEST(RoadSurfaceGrid, FollowsTheBuiltinImsMap) {
  // IMS: 9.2° banked turns, the elevation of the map's loop.
  const Track& track = BuiltinImsTrack();
  const RoadSurfaceGrid grid(track);
  ExpectMatchesTheSurface(track, grid, 0.01);
  // Tiles only along the road: an oval 4 km long, ~20 m wide, in 16 m tiles.
  EXPECT_LT(grid.tiles(), 2000u);
}

TEST(RoadSurfaceGrid, IsNotThereOffTheRoad) {
  const Track track = fixtures::CircleTrack({.radius = 100.0, .width = 10.0});
  const RoadSurfaceGrid grid(track, 0.5, 0.5);
  for (const double d : {-12.0, 12.0, 40.0}) {
    const Vec2 p = track.ToMap(10.0, d);
    EXPECT_TRUE(std::isnan(grid.HeightAt(p.x, p.y))) << d;
  }
  EXPECT_TRUE(std::isnan(grid.HeightAt(1e4, -1e4)));
  EXPECT_TRUE(std::isnan(grid.HeightAt(NAN, 0.0)));
  EXPECT_TRUE(std::isnan(grid.HeightAt(0.0, 0.0)));  // the circle's centre
  const Vec2 edge = track.ToMap(10.0, 10.2);         // within the margin
  EXPECT_NEAR(grid.HeightAt(edge.x, edge.y), 0.0, 1e-6);
}

// At() gives HeightAt()'s height and the distance beyond the nearer limit, against the track's
// own Frenet limits at random points on the road and in the margin (away from the centreline,
// where the distance's kink between the two limits is). Within a metre of a limit, where the
// distance decides anything, it is within `tolerance`: a node takes its limits from the nearest
// sample, up to a quarter cell away along s, so where a width changes fast along s (IMS's pit
// entry widens by ~1 m per metre at s ≈ 1620 m) the distance is off by up to that change.
void ExpectBeyondLimitsMatches(const Track& track, const RoadSurfaceGrid& grid, double margin,
                               double tolerance) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  int inside = 0, beyond = 0;
  std::string where;
  for (int k = 0; k < 5000; ++k) {
    const double s = track.Length() * unit(rng);
    const double right = track.WidthRight(s), left = track.WidthLeft(s);
    const double d = -right - 0.4 * margin + (left + right + 0.8 * margin) * unit(rng);
    if (std::abs(d - 0.5 * (left - right)) < 2.0) continue;  // the kink between the limits
    const Vec2 p = track.ToMap(s, d);
    const RoadSurfaceGrid::Sample at = grid.At(p.x, p.y);
    ASSERT_FALSE(std::isnan(at.beyond_limits)) << "s " << s << " d " << d;
    EXPECT_EQ(at.height, grid.HeightAt(p.x, p.y));
    const double truth = std::max(d - left, -right - d);
    (truth < 0.0 ? inside : beyond)++;
    if (std::abs(truth) > 1.0) continue;
    if (std::abs(at.beyond_limits - truth) > worst) {
      worst = std::abs(at.beyond_limits - truth);
      where = "s " + std::to_string(s) + " d " + std::to_string(d) + " limits " +
              std::to_string(-right) + " " + std::to_string(left);
    }
  }
  EXPECT_LT(worst, tolerance) << where;
  EXPECT_GT(inside, 100);
  EXPECT_GT(beyond, 50);
}

TEST(RoadSurfaceGrid, SaysHowFarBeyondTheLimitsAPointIs) {
  const Track circle = fixtures::CircleTrack({.radius = 100.0, .width = 10.0, .banking = -0.16});
  ExpectBeyondLimitsMatches(circle, RoadSurfaceGrid(circle, 0.5, 0.5), 0.5, 0.01);
  const Track& ims = BuiltinImsTrack();
  ExpectBeyondLimitsMatches(ims, RoadSurfaceGrid(ims), 0.5, 0.15);
  const RoadSurfaceGrid grid(circle, 0.5, 0.5);
  EXPECT_TRUE(std::isnan(grid.At(NAN, 0.0).beyond_limits));
  const Vec2 off = circle.ToMap(10.0, 12.0);
  EXPECT_TRUE(std::isnan(grid.At(off.x, off.y).height));
}

}  // namespace
}  // namespace slipstream
