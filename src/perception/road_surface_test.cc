#include "perception/road_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

}  // namespace
}  // namespace slipstream
