#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "geometry/vec3.h"

namespace slipstream {

struct ClusterParams {
  /// m: points closer than this (3D) are in one cluster. It has to span a sparse sensor's column
  /// spacing where cars are still to be seen: the competition LiDAR fires 360 columns a turn, 1°,
  /// so one ring's points on a car 60 m away are 1.05 m apart; with 0.7 every car beyond 40 m fell
  /// apart into single points (docs/experiments/tracking.md, "Sixth pass").
  double tolerance = 1.1;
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

/// A cluster's box and centroid from its members (point indices), summed in the members' order.
Cluster SummarizeCluster(std::span<const Vec3> points, std::span<const std::uint32_t> members);

/// Euclidean clustering (the paper's baseline, Autoware.Auto's euclidean_cluster design): the
/// connected components of the graph joining points closer than `tolerance` (3D). Points are
/// binned into columns of `tolerance` × `tolerance` cells in (x, y), through an open-addressing
/// hash table, and placed column by column (a counting sort); a column's 9 neighbours are looked
/// up once per column rather than once per point. Columns, not voxels: a LiDAR's obstacle points
/// lie in a layer a few cells high over the road, most columns hold one or two points, and 9
/// hash probes per column cost a third of a voxel's 27 (the competition scan: 131 → 88 µs; the
/// distance test stays 3D, so the clusters are the same). Clusters grow by flood fill, each point
/// taken once; within a column the points already taken are kept at the front, so a dense column
/// (a wall) stops costing once absorbed. Buffers are reused across calls.
class EuclideanClusterer {
 public:
  explicit EuclideanClusterer(const ClusterParams& params = {}) : params_(params) {}

  /// Clusters of `points`; `label[i]` is the cluster index of point i, or -1 (noise / too small;
  /// a point not finite, or beyond ±2^20 tolerances of the origin, is noise).
  /// Cluster ids are in order of their lowest point index (the order PCL's flood fill finds them
  /// in), whatever order the grid visits them in.
  std::vector<Cluster> Segment(std::span<const Vec3> points, std::vector<std::int32_t>& label);

 private:
  struct Cell {
    std::uint64_t key;
    std::uint32_t unvisited;  // [begin, unvisited) already clustered
    std::uint32_t end;
    std::int32_t neighbours = -1;  // offset of its neighbour list in neighbours_, -1 not yet
    std::uint32_t neighbour_count = 0;
  };
  // The cells within one cell of `cell` (itself included), found on first use.
  std::span<const std::uint32_t> Neighbours(std::uint32_t cell);

  ClusterParams params_;
  std::vector<std::uint32_t> order_;    // the points in cell order (within a cell: taken first)
  std::vector<Vec3> placed_;            // their coordinates in the same order, scanned contiguously
  std::vector<std::uint32_t> cell_of_;  // per point, its cell's index in cells_
  std::vector<std::uint32_t> stack_;
  std::vector<std::uint32_t> sizes_;    // per component in the grid's order
  std::vector<std::int32_t> renumber_;  // grid's id -> cluster id, -1 dropped (size)
  std::vector<Cell> cells_;             // sorted by key
  // Open addressing, linear probing: (key, cell index + 1), 0 = empty; a power of two at least
  // twice the cells.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> table_;
  std::uint64_t table_mask_ = 0;
  int table_shift_ = 64;
  std::int64_t Find(std::uint64_t key) const;
  std::vector<std::uint32_t> neighbours_;
};

}  // namespace slipstream
