#include "perception/kd_tree_cluster.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>
#include <utility>

namespace slipstream {
namespace {

struct Cloud {
  std::span<const Vec3> points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return dim == 0 ? points[i].x : (dim == 1 ? points[i].y : points[i].z);
  }
  template <class Bbox>
  bool kdtree_get_bbox(Bbox&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud,
                                                 3, std::uint32_t>;

// nanoflann's leaves keep a point when dist < worstDist(); the clusterer's rule is
// dist <= radius², so the bound is the next double above it.
struct WithinRadius {
  double radius2, bound;  // bound: std::nextafter(radius2, INFINITY)
  std::vector<std::uint32_t>* found;
  std::size_t size() const { return found->size(); }
  bool full() const { return true; }
  bool addPoint(double dist2, std::uint32_t index) {
    if (dist2 <= radius2) found->push_back(index);
    return true;
  }
  double worstDist() const { return bound; }
};

}  // namespace

std::vector<Cluster> KdTreeEuclideanClusters(std::span<const Vec3> points,
                                             const ClusterParams& params,
                                             std::vector<std::int32_t>& label) {
  const Cloud cloud{points};
  Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  const double radius2 = params.tolerance * params.tolerance;
  const double bound = std::nextafter(radius2, INFINITY);
  label.assign(points.size(), -2);  // -2 not yet in a cluster
  std::vector<Cluster> clusters;
  std::vector<std::uint32_t> queue, found;
  for (std::uint32_t seed = 0; seed < points.size(); ++seed) {
    if (label[seed] != -2) continue;
    const auto id = static_cast<std::int32_t>(clusters.size());
    queue.assign(1, seed);
    label[seed] = id;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      found.clear();
      WithinRadius result{radius2, bound, &found};
      const Vec3& p = points[queue[q]];
      const double query[3] = {p.x, p.y, p.z};
      tree.findNeighbors(result, query, nanoflann::SearchParams(32, 0.0f, false));
      for (const std::uint32_t j : found) {
        if (label[j] != -2) continue;
        label[j] = id;
        queue.push_back(j);
      }
    }
    const int size = static_cast<int>(queue.size());
    if (size < params.min_points || size > params.max_points) {
      for (const std::uint32_t m : queue) label[m] = -1;
      continue;
    }
    std::sort(queue.begin(), queue.end());
    clusters.push_back(SummarizeCluster(points, queue));
  }
  return clusters;
}

}  // namespace slipstream
