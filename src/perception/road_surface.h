#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "geometry/vec3.h"
#include "track/track.h"

namespace slipstream {

/// The track's road surface (Track::SurfaceHeight: elevation plus banking across) as a height grid
/// in the map frame, for per-point lookups at LiDAR rates: a point's height over the road is one
/// bilinear interpolation, where a Frenet projection per point would cost ~100× more.
///
/// Nodes every `cell` metres carry the height of the surface at the node; only nodes on the road
/// (within the limits plus `margin`) are stored, in 32 × 32-node tiles allocated where the road
/// runs. A crossing (bridge) keeps one of its two surfaces per node: the lookups there are wrong
/// for the other pass.
class RoadSurfaceGrid {
 public:
  RoadSurfaceGrid() = default;
  /// `cell` > 0, `margin` >= 0 (m).
  RoadSurfaceGrid(const Track& track, double cell = 0.5, double margin = 0.5);

  /// The road's height at map (x, y), bilinear between the four nodes around it; NaN where any of
  /// them is off the road (the point is off the map).
  double HeightAt(double x, double y) const;

  /// The road's height and how far (m, across the track) map (x, y) lies beyond the nearer track
  /// limit (negative inside the limits), both bilinear between the four nodes around it: one
  /// lookup where a Frenet projection would say the same at ~100× the cost. Both NaN off the map.
  /// The distance is exact on a straight road away from the centreline (it is linear in d there
  /// on either side) and off by the surface's curvature times a cell squared elsewhere.
  struct Sample {
    double height, beyond_limits;
  };
  Sample At(double x, double y) const;

  double cell() const { return cell_; }
  std::size_t tiles() const { return tile_heights_.size() / (kTile * kTile); }

 private:
  static constexpr int kTileBits = 5;
  static constexpr int kTile = 1 << kTileBits;
  // The storage offset of node (i, j) (grid indices from the origin), -1 when its tile has no
  // road.
  std::ptrdiff_t NodeOffset(std::size_t i, std::size_t j) const {
    const std::size_t ti = i >> kTileBits, tj = j >> kTileBits;
    if (ti >= tiles_x_ || tj >= tiles_y_) return -1;
    const std::int32_t index = tile_index_[ti * tiles_y_ + tj];
    if (index < 0) return -1;
    return static_cast<std::ptrdiff_t>((static_cast<std::size_t>(index) << (2 * kTileBits)) +
                                       ((i & (kTile - 1)) << kTileBits) + (j & (kTile - 1)));
  }
  // The stored height of node (i, j), NaN when off the road.
  float Node(std::size_t i, std::size_t j) const {
    const std::ptrdiff_t k = NodeOffset(i, j);
    return k < 0 ? std::numeric_limits<float>::quiet_NaN()
                 : tile_heights_[static_cast<std::size_t>(k)];
  }
  // The grid indices of map (x, y)'s cell and its place in it; false off the grid or for NaN.
  bool Locate(double x, double y, std::size_t& i, std::size_t& j, double& u, double& v) const;

  double cell_ = 0.5, inverse_cell_ = 2.0;
  double x0_ = 0.0, y0_ = 0.0;  // map position of node (0, 0)
  std::size_t tiles_x_ = 0, tiles_y_ = 0;
  std::vector<std::int32_t> tile_index_;  // tiles_x_ × tiles_y_, −1: no road in the tile
  std::vector<float> tile_heights_;       // kTile² per allocated tile
  std::vector<float> tile_beyond_;        // the same nodes' distance beyond the limits
};

}  // namespace slipstream
