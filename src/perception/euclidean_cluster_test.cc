#include "perception/euclidean_cluster.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <set>
#include <vector>

namespace slipstream {
namespace {

TEST(EuclideanCluster, TwoCarsAndNoise) {
  std::vector<Vec3> points;
  for (int i = 0; i <= 15; ++i)  // x 10 .. 14.5
    for (int k = 0; k < 4; ++k) points.push_back({10.0 + 0.3 * i, 2.0, 0.3 * k});
  for (int j = 0; j < 6; ++j)
    for (int k = 0; k < 4; ++k) points.push_back({30.0, -3.0 + 0.3 * j, 0.3 * k});
  points.push_back({50.0, 0.0, 0.0});  // a lone point: below min_points
  EuclideanClusterer clusterer({.tolerance = 0.7, .min_points = 3, .max_points = 1000});
  std::vector<std::int32_t> label;
  const auto clusters = clusterer.Segment(points, label);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].min.x, 10.0, 1e-9);
  EXPECT_NEAR(clusters[0].max.x, 14.5, 1e-9);
  EXPECT_NEAR(clusters[1].centroid.x, 30.0, 1e-9);
  EXPECT_EQ(label.back(), -1);
  EXPECT_EQ(label.front(), 0);
  EXPECT_EQ(clusters[0].points + clusters[1].points + 1, static_cast<int>(points.size()));
}

TEST(EuclideanCluster, ChainsWithinToleranceOnly) {
  const std::vector<Vec3> points = {{0, 0, 0}, {0.6, 0, 0}, {1.2, 0, 0}, {2.0, 0, 0}};
  EuclideanClusterer clusterer({.tolerance = 0.7, .min_points = 1, .max_points = 10});
  std::vector<std::int32_t> label;
  const auto clusters = clusterer.Segment(points, label);
  ASSERT_EQ(clusters.size(), 2u);  // 1.2 -> 2.0 is 0.8 apart
  EXPECT_EQ(label[2], label[0]);
  EXPECT_NE(label[3], label[0]);
}

TEST(EuclideanCluster, MatchesBruteForceConnectedComponents) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> xy(0.0, 15.0), z(0.0, 1.5);
  std::vector<Vec3> points(400);
  for (auto& p : points) p = {xy(rng), xy(rng), z(rng)};
  const double tol = 0.7;
  // Brute force: union-find over all pairs within the tolerance.
  std::vector<std::size_t> parent(points.size());
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      const double dx = points[i].x - points[j].x, dy = points[i].y - points[j].y,
                   dz = points[i].z - points[j].z;
      if (dx * dx + dy * dy + dz * dz <= tol * tol) parent[find(i)] = find(j);
    }
  EuclideanClusterer clusterer({.tolerance = tol, .min_points = 1, .max_points = 100000});
  std::vector<std::int32_t> label;
  const auto clusters = clusterer.Segment(points, label);
  std::set<std::size_t> roots;
  for (std::size_t i = 0; i < points.size(); ++i) roots.insert(find(i));
  EXPECT_EQ(clusters.size(), roots.size());
  // Same partition: two points share a label exactly when they share a root.
  for (std::size_t i = 0; i < points.size(); i += 7)
    for (std::size_t j = 0; j < points.size(); j += 5) {
      ASSERT_EQ(label[i] == label[j], find(i) == find(j)) << i << " " << j;
    }
}

}  // namespace
}  // namespace slipstream
