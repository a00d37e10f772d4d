#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "geometry/vec3.h"

namespace slipstream {

struct ClusterParams {
  double tolerance = 0.7;  ///< m: points closer than this (3D) are in one cluster
  int min_points = 3;
  int max_points = 10000;
};

std::string Validate(const ClusterParams& params);

/// A cluster and its axis-aligned box in the points' frame.
struct Cluster {
  Vec3 centroid;
  Vec3 min, max;
  int points = 0;
};

/// Euclidean clustering (the paper's baseline, Autoware.Auto's euclidean_cluster design): points
/// are hashed into a voxel grid of `tolerance`-sized cells (sorted by cell key, each cell's run
/// found through a hash map), and clusters grow by flood fill over the 27 neighbouring cells (each
/// point is visited once). Buffers are reused across calls.
class EuclideanClusterer {
 public:
  explicit EuclideanClusterer(const ClusterParams& params = {}) : params_(params) {}

  /// Clusters of `points`; `label[i]` is the cluster index of point i, or -1 (noise / too small).
  std::vector<Cluster> Segment(std::span<const Vec3> points, std::vector<std::int32_t>& label);

 private:
  ClusterParams params_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> order_;
  std::vector<std::uint32_t> stack_;
  struct CellRun {
    std::uint32_t unvisited;  // [begin, unvisited) already clustered; the run starts at begin
    std::uint32_t end;
  };
  std::unordered_map<std::uint64_t, CellRun> cells_;
  std::vector<std::uint64_t> cell_keys_;  // in sorted order
};

}  // namespace slipstream
