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

  double cell() const { return cell_; }
  std::size_t tiles() const { return tile_heights_.size() / (kTile * kTile); }

 private:
  static constexpr int kTileBits = 5;
  static constexpr int kTile = 1 << kTileBits;
  // The stored height of node (i, j) (grid indices from the origin), NaN when off the road.
  float Node(std::size_t i, std::size_t j) const {
    const std::size_t ti = i >> kTileBits, tj = j >> kTileBits;
    if (ti >= tiles_x_ || tj >= tiles_y_) return std::numeric_limits<float>::quiet_NaN();
    const std::int32_t index = tile_index_[ti * tiles_y_ + tj];
    if (index < 0) return std::numeric_limits<float>::quiet_NaN();
    return tile_heights_[(static_cast<std::size_t>(index) << (2 * kTileBits)) +
                         ((i & (kTile - 1)) << kTileBits) + (j & (kTile - 1))];
  }

  double cell_ = 0.5, inverse_cell_ = 2.0;
  double x0_ = 0.0, y0_ = 0.0;  // map position of node (0, 0)
  std::size_t tiles_x_ = 0, tiles_y_ = 0;
  std::vector<std::int32_t> tile_index_;  // tiles_x_ × tiles_y_, −1: no road in the tile
  std::vector<float> tile_heights_;       // kTile² per allocated tile
};

}  // namespace slipstream
