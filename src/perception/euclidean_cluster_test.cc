#include "perception/euclidean_cluster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "perception/kd_tree_cluster.h"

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

// The grid's columns span every height: points above each other in one column join only
// within the tolerance in 3D, and a column's dropped (too small) component keeps its neighbours'.
TEST(EuclideanCluster, OneColumnSeparatesByHeight) {
  const std::vector<Vec3> points = {{0.1, 0.1, 0.0}, {0.1, 0.1, 0.5}, {0.1, 0.1, 1.0},
                                    {0.1, 0.1, 2.0}, {0.2, 0.1, 2.6}, {0.1, 0.2, 4.0}};
  EuclideanClusterer clusterer({.tolerance = 0.7, .min_points = 2, .max_points = 10});
  std::vector<std::int32_t> label;
  const auto clusters = clusterer.Segment(points, label);
  ASSERT_EQ(clusters.size(), 2u);  // 0 .. 1.0 chained, 2.0 .. 2.6 a pair, 4.0 alone (dropped)
  EXPECT_EQ(label[0], 0);
  EXPECT_EQ(label[2], 0);
  EXPECT_EQ(label[3], 1);
  EXPECT_EQ(label[4], 1);
  EXPECT_EQ(label[5], -1);
  EXPECT_EQ(clusters[0].points, 3);
  EXPECT_NEAR(clusters[0].centroid.z, 0.5, 1e-12);
  EXPECT_NEAR(clusters[1].max.z, 2.6, 1e-12);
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

// The grid's clustering and the k-d-tree flood fill it is benchmarked against give the same
// labels and the same clusters, bit for bit.
void ExpectSameAsKdTree(const std::vector<Vec3>& points, const ClusterParams& params) {
  EuclideanClusterer clusterer(params);
  std::vector<std::int32_t> label, reference_label;
  const std::vector<Cluster> clusters = clusterer.Segment(points, label);
  const std::vector<Cluster> reference = KdTreeEuclideanClusters(points, params, reference_label);
  ASSERT_EQ(label.size(), reference_label.size());
  for (std::size_t i = 0; i < label.size(); ++i) {
    ASSERT_EQ(label[i], reference_label[i])
        << "point " << i << " (" << points[i].x << ", " << points[i].y << ", " << points[i].z
        << ") of " << points.size() << ", tolerance " << params.tolerance;
  }
  ASSERT_EQ(clusters.size(), reference.size());
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    EXPECT_EQ(clusters[k].points, reference[k].points);
    EXPECT_EQ(clusters[k].centroid.x, reference[k].centroid.x);
    EXPECT_EQ(clusters[k].centroid.y, reference[k].centroid.y);
    EXPECT_EQ(clusters[k].centroid.z, reference[k].centroid.z);
    EXPECT_EQ(clusters[k].min.x, reference[k].min.x);
    EXPECT_EQ(clusters[k].max.z, reference[k].max.z);
  }
}

TEST(EuclideanCluster, IdenticalToTheKdTreeFloodFillOnRandomClouds) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    std::uniform_real_distribution<double> xy(-20.0, 20.0), z(-1.0, 1.5);
    std::vector<Vec3> points(static_cast<std::size_t>(50 + 100 * trial));
    for (auto& p : points) p = {xy(rng), xy(rng), z(rng)};
    ExpectSameAsKdTree(points, {.tolerance = 0.7, .min_points = 3, .max_points = 200});
    ExpectSameAsKdTree(points, {.tolerance = 1.5, .min_points = 1, .max_points = 100000});
  }
}

// A spinning LiDAR's structure: rings of points 0.2° apart around the sensor, with walls along
// two lines and cars as boxes, duplicated points, and pairs exactly one tolerance apart on a
// binary-exact grid (the <= rule on the boundary).
TEST(EuclideanCluster, IdenticalToTheKdTreeFloodFillOnLidarLikeClouds) {
  std::vector<Vec3> points;
  for (int ring = 0; ring < 8; ++ring) {
    const double r = 6.0 + 4.0 * ring;
    for (double a = -M_PI; a < M_PI; a += 0.2 * M_PI / 180.0) {
      const Vec3 p{r * std::cos(a), r * std::sin(a), -0.3 + 0.1 * ring};
      if (std::abs(p.y) < 12.0) points.push_back(p);
    }
  }
  for (double x = -60.0; x < 60.0; x += 0.05)
    for (const double z : {0.2, 0.6, 1.0}) points.push_back({x, 12.5, z});
  for (int car = 0; car < 5; ++car)
    for (double x = 0.0; x < 4.9; x += 0.1)
      for (double z = 0.2; z < 1.0; z += 0.15) points.push_back({10.0 * car + x, -3.0, z});
  points.push_back(points[17]);
  points.push_back(points[17]);
  for (int k = 0; k < 10; ++k) {
    points.push_back({-80.0 + 0.5 * k, 30.0, 0.0});  // 0.5 apart: one tolerance of 0.5
  }
  ExpectSameAsKdTree(points, {.tolerance = 0.7, .min_points = 3, .max_points = 10000});
  ExpectSameAsKdTree(points, {.tolerance = 0.5, .min_points = 2, .max_points = 500});
  // The boundary pairs join at tolerance 0.5 (<=): one cluster of the ten.
  EuclideanClusterer clusterer({.tolerance = 0.5, .min_points = 10, .max_points = 10});
  std::vector<std::int32_t> label;
  const auto clusters = clusterer.Segment(points, label);
  EXPECT_EQ(label.back(), label[label.size() - 10]);
  EXPECT_GE(label.back(), 0);
}

TEST(EuclideanCluster, NonFiniteAndFarPointsAreNoise) {
  std::vector<Vec3> points = {{0, 0, 0},        {0.3, 0, 0},  {NAN, 0, 0}, {0.6, 0, 0},
                              {0, INFINITY, 0}, {1e12, 0, 0}, {0.9, 0, 0}};
  EuclideanClusterer clusterer({.tolerance = 0.7, .min_points = 2, .max_points = 10});
  std::vector<std::int32_t> label;
  const auto clusters = clusterer.Segment(points, label);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].points, 4);
  EXPECT_EQ(label, (std::vector<std::int32_t>{0, 0, -1, 0, -1, -1, 0}));
}

TEST(EuclideanCluster, AnEmptyCloudHasNoClusters) {
  EuclideanClusterer clusterer;
  std::vector<std::int32_t> label{1, 2};
  EXPECT_TRUE(clusterer.Segment({}, label).empty());
  EXPECT_TRUE(label.empty());
  EXPECT_TRUE(KdTreeEuclideanClusters({}, {}, label).empty());
}

}  // namespace
}  // namespace slipstream
