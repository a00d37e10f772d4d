#include "perception/euclidean_cluster.h"

#include <algorithm>
#include <cmath>

namespace slipstream {
namespace {

std::uint64_t Key(std::int64_t x, std::int64_t y) {
  // 32 bits per axis, offset to be non-negative (the points are within ±2^20 cells).
  constexpr std::int64_t kOffset = 1 << 20;
  return (static_cast<std::uint64_t>(x + kOffset) << 32) | static_cast<std::uint64_t>(y + kOffset);
}

}  // namespace

namespace {

// One member of a cluster of c.points members: its share of the centroid and the box.
void AddMember(Cluster& c, const Vec3& p) {
  const int size = c.points;
  c.centroid = {c.centroid.x + p.x / size, c.centroid.y + p.y / size, c.centroid.z + p.z / size};
  c.min = {std::min(c.min.x, p.x), std::min(c.min.y, p.y), std::min(c.min.z, p.z)};
  c.max = {std::max(c.max.x, p.x), std::max(c.max.y, p.y), std::max(c.max.z, p.z)};
}

}  // namespace

Cluster SummarizeCluster(std::span<const Vec3> points, std::span<const std::uint32_t> members) {
  Cluster c;
  c.points = static_cast<int>(members.size());
  if (members.empty()) return c;
  c.min = c.max = points[members[0]];
  for (const std::uint32_t m : members) AddMember(c, points[m]);
  return c;
}

std::string Validate(const ClusterParams& p) {
  if (!(p.tolerance > 0.0)) return "tolerance: must be > 0";
  if (p.min_points < 1) return "min_points: must be >= 1";
  if (p.max_points < p.min_points) return "max_points: must be >= min_points";
  return "";
}

std::int64_t EuclideanClusterer::Find(std::uint64_t key) const {
  // Fibonacci hashing: the top bits of key × 2^64/φ spread the packed coordinates.
  std::uint64_t slot = (key * 0x9E3779B97F4A7C15ull) >> table_shift_;
  while (true) {
    const auto& [k, cell] = table_[slot];
    if (cell == 0) return -1;
    if (k == key) return static_cast<std::int64_t>(cell) - 1;
    slot = (slot + 1) & table_mask_;
  }
}

std::span<const std::uint32_t> EuclideanClusterer::Neighbours(std::uint32_t cell) {
  Cell& c = cells_[cell];
  if (c.neighbours < 0) {
    c.neighbours = static_cast<std::int32_t>(neighbours_.size());
    // Keys are x << 32 | y, offset to be non-negative: a neighbour's key is the sum.
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const std::uint64_t key =
            c.key + static_cast<std::uint64_t>(dx * (std::int64_t{1} << 32) + dy);
        const std::int64_t found = Find(key);
        if (found >= 0) neighbours_.push_back(static_cast<std::uint32_t>(found));
      }
    }
    c.neighbour_count =
        static_cast<std::uint32_t>(neighbours_.size()) - static_cast<std::uint32_t>(c.neighbours);
  }
  return {neighbours_.data() + c.neighbours, c.neighbour_count};
}

std::vector<Cluster> EuclideanClusterer::Segment(std::span<const Vec3> points,
                                                 std::vector<std::int32_t>& label) {
  const std::size_t n = points.size();
  const double inv = 1.0 / params_.tolerance;
  const double tol2 = params_.tolerance * params_.tolerance;
  // The occupied cells, in order of their first point, through the hash table (sized for every
  // point in a cell of its own), then the points placed cell by cell (a counting sort: within a
  // cell in point order).
  int bits = 4;
  while ((std::size_t{1} << bits) < 2 * n) ++bits;
  table_shift_ = 64 - bits;
  table_mask_ = (std::uint64_t{1} << bits) - 1;
  table_.assign(std::size_t{1} << bits, {0, 0});
  cells_.clear();
  neighbours_.clear();
  cell_of_.resize(n);
  constexpr std::uint32_t kNoCell = ~std::uint32_t{0};
  // Coordinates beyond the keys' ±2^20 cells (or not finite) would alias: such a point is noise.
  const double limit = 1048575.0 * params_.tolerance;
  std::size_t placed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = points[i];
    if (!(std::abs(p.x) < limit && std::abs(p.y) < limit && std::abs(p.z) < limit)) {
      cell_of_[i] = kNoCell;
      continue;
    }
    ++placed;
    const std::uint64_t key = Key(static_cast<std::int64_t>(std::floor(p.x * inv)),
                                  static_cast<std::int64_t>(std::floor(p.y * inv)));
    std::uint64_t slot = (key * 0x9E3779B97F4A7C15ull) >> table_shift_;
    while (table_[slot].second != 0 && table_[slot].first != key) slot = (slot + 1) & table_mask_;
    if (table_[slot].second == 0) {
      table_[slot] = {key, static_cast<std::uint32_t>(cells_.size() + 1)};
      cells_.push_back({key, 0, 0});
    }
    const std::uint32_t c = table_[slot].second - 1;
    cell_of_[i] = c;
    ++cells_[c].end;  // the count, for now
  }
  std::uint32_t begin = 0;
  for (Cell& c : cells_) {
    c.unvisited = begin;  // the placing cursor, for now
    begin += c.end;
    c.end = begin;
  }
  order_.resize(placed);
  placed_.resize(placed);
  for (std::size_t i = 0; i < n; ++i) {
    if (cell_of_[i] == kNoCell) continue;
    const std::uint32_t k = cells_[cell_of_[i]].unvisited++;
    order_[k] = static_cast<std::uint32_t>(i);
    placed_[k] = points[i];
  }
  // Each cursor stopped at its cell's end; the cells lie back to back.
  begin = 0;
  for (Cell& c : cells_) {
    c.unvisited = begin;
    begin = c.end;
  }
  label.assign(n, -2);  // -2 unvisited
  for (std::size_t i = 0; i < n; ++i) {
    if (cell_of_[i] == kNoCell) label[i] = -1;
  }
  // The flood fill gives each component a grid id and a size; one pass in point order then
  // numbers the kept components by their lowest point (the order PCL's flood fill finds them in)
  // and sums each one's centroid in point order, so neither depends on the grid's traversal and
  // nothing is sorted.
  sizes_.clear();
  const auto take = [&](Cell& cell, std::uint32_t position, std::int32_t id) {
    const std::uint32_t j = order_[position];
    std::swap(order_[position], order_[cell.unvisited]);
    std::swap(placed_[position], placed_[cell.unvisited]);
    ++cell.unvisited;
    label[j] = id;
    stack_.push_back(j);
  };
  for (std::uint32_t seed = 0; seed < cells_.size(); ++seed) {
    while (cells_[seed].unvisited < cells_[seed].end) {
      const auto id = static_cast<std::int32_t>(sizes_.size());
      std::uint32_t size = 0;
      stack_.clear();
      take(cells_[seed], cells_[seed].unvisited, id);
      while (!stack_.empty()) {
        const std::uint32_t i = stack_.back();
        stack_.pop_back();
        ++size;
        const Vec3 pi = points[i];
        for (const std::uint32_t c : Neighbours(cell_of_[i])) {
          Cell& cell = cells_[c];
          for (std::uint32_t k = cell.unvisited; k < cell.end; ++k) {
            const Vec3& pj = placed_[k];
            const double ex = pj.x - pi.x, ey = pj.y - pi.y, ez = pj.z - pi.z;
            if (ex * ex + ey * ey + ez * ez <= tol2) take(cell, k, id);
          }
        }
      }
      sizes_.push_back(size);
    }
  }
  constexpr std::int32_t kUnnumbered = -2, kDropped = -1;
  renumber_.resize(sizes_.size());
  for (std::size_t g = 0; g < sizes_.size(); ++g) {
    const auto size = static_cast<int>(sizes_[g]);
    renumber_[g] = size < params_.min_points || size > params_.max_points ? kDropped : kUnnumbered;
  }
  std::vector<Cluster> ordered;
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t& l = label[i];
    if (l < 0) continue;
    std::int32_t& id = renumber_[static_cast<std::size_t>(l)];
    if (id == kUnnumbered) {
      id = static_cast<std::int32_t>(ordered.size());
      Cluster c;
      c.points = static_cast<int>(sizes_[static_cast<std::size_t>(l)]);
      c.min = c.max = points[i];
      ordered.push_back(c);
    }
    l = id;
    if (id < 0) continue;
    // As SummarizeCluster sums, in point order.
    AddMember(ordered[static_cast<std::size_t>(id)], points[i]);
  }
  return ordered;
}

}  // namespace slipstream
