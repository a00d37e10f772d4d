#include "perception/road_surface.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"

namespace slipstream {
namespace {

constexpr float kOff = std::numeric_limits<float>::quiet_NaN();

// The centerline and the surface's slopes at one s.
struct Station {
  Vec2 center, tangent, normal;  // normal: to the left
  double elevation, grade, tan_banking, d_min, d_max;
  double right_limit, left_limit;  // d of the track limits (without the margin)
};

}  // namespace

RoadSurfaceGrid::RoadSurfaceGrid(const Track& track, double cell, double margin)
    : cell_(cell), inverse_cell_(1.0 / cell) {
  SLIPSTREAM_DEMAND(cell > 0.0 && margin >= 0.0, "RoadSurfaceGrid: cell {} margin {}", cell,
                    margin);
  // Samples at half a cell along s and across d: every node on the road has one within 0.36 of a
  // cell, and takes its height from the nearest through the surface's slopes there (first order:
  // the error is the surface's curvature times the offset squared, well under a centimetre).
  const double step = 0.5 * cell;
  const double length = track.Length();
  const auto count = static_cast<std::size_t>(std::ceil(length / step));
  std::vector<Station> stations(count);
  double min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
  for (std::size_t k = 0; k < count; ++k) {
    const double s = length * static_cast<double>(k) / static_cast<double>(count);
    const CurvePoint c = track.centerline().Evaluate(s);
    Station& st = stations[k];
    st.center = c.position;
    st.tangent = {std::cos(c.heading), std::sin(c.heading)};
    st.normal = {-st.tangent.y, st.tangent.x};
    st.elevation = track.Elevation(s);
    st.grade = track.Grade(s);
    st.tan_banking = std::tan(track.Banking(s));
    st.d_min = -(track.WidthRight(s) + margin);
    st.d_max = track.WidthLeft(s) + margin;
    st.right_limit = -track.WidthRight(s);
    st.left_limit = track.WidthLeft(s);
    for (const double d : {st.d_min, st.d_max}) {
      const Vec2 p = st.center + d * st.normal;
      min_x = std::min(min_x, p.x);
      max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y);
      max_y = std::max(max_y, p.y);
    }
  }
  // One cell of slack around the road, so that every node a lookup reads has its tile slot.
  x0_ = min_x - cell;
  y0_ = min_y - cell;
  const double span = kTile * cell;
  tiles_x_ = static_cast<std::size_t>(std::ceil((max_x + cell - x0_) / span)) + 1;
  tiles_y_ = static_cast<std::size_t>(std::ceil((max_y + cell - y0_) / span)) + 1;
  tile_index_.assign(static_cast<std::size_t>(tiles_x_ * tiles_y_), -1);
  std::vector<float> nearest;  // per node: the squared distance (in cells) of its sample
  for (const Station& st : stations) {
    const int across = static_cast<int>(std::ceil((st.d_max - st.d_min) / step));
    for (int m = 0; m <= across; ++m) {
      const double d = st.d_min + (st.d_max - st.d_min) * m / std::max(1, across);
      const Vec2 p = st.center + d * st.normal;
      const double fi = (p.x - x0_) / cell, fj = (p.y - y0_) / cell;
      const auto i = static_cast<std::size_t>(std::lround(fi));
      const auto j = static_cast<std::size_t>(std::lround(fj));
      const std::size_t tile = (i >> kTileBits) * tiles_y_ + (j >> kTileBits);
      std::int32_t& index = tile_index_[tile];
      if (index < 0) {
        index = static_cast<std::int32_t>(tile_heights_.size() / (kTile * kTile));
        tile_heights_.resize(tile_heights_.size() + kTile * kTile, kOff);
        tile_beyond_.resize(tile_heights_.size(), kOff);
        nearest.resize(tile_heights_.size(), INFINITY);
      }
      const std::size_t node = (static_cast<std::size_t>(index) << (2 * kTileBits)) +
                               ((i & (kTile - 1)) << kTileBits) + (j & (kTile - 1));
      const double di = fi - static_cast<double>(i), dj = fj - static_cast<double>(j);
      const auto dist2 = static_cast<float>(di * di + dj * dj);
      if (dist2 >= nearest[node]) continue;
      nearest[node] = dist2;
      // The node's height from this sample: z = elevation + d tan(banking), moved by the node's
      // offset along the tangent (the grade) and the normal (the banking).
      const Vec2 offset{-di * cell, -dj * cell};
      const double along = offset.x * st.tangent.x + offset.y * st.tangent.y;
      const double lateral = offset.x * st.normal.x + offset.y * st.normal.y;
      tile_heights_[node] = static_cast<float>(st.elevation + d * st.tan_banking +
                                               along * st.grade + lateral * st.tan_banking);
      const double d_node = d + lateral;
      tile_beyond_[node] =
          static_cast<float>(std::max(d_node - st.left_limit, st.right_limit - d_node));
    }
  }
}

bool RoadSurfaceGrid::Locate(double x, double y, std::size_t& i, std::size_t& j, double& u,
                             double& v) const {
  const double fi = (x - x0_) * inverse_cell_, fj = (y - y0_) * inverse_cell_;
  // Also false for NaN; the upper bound keeps the conversion defined (Node checks the tiles).
  if (!(fi >= 0.0 && fj >= 0.0 && fi < 1e9 && fj < 1e9)) return false;
  i = static_cast<std::size_t>(fi);
  j = static_cast<std::size_t>(fj);
  u = fi - static_cast<double>(i);
  v = fj - static_cast<double>(j);
  return true;
}

RoadSurfaceGrid::Sample RoadSurfaceGrid::At(double x, double y) const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t i = 0, j = 0;
  double u = 0.0, v = 0.0;
  if (!Locate(x, y, i, j, u, v)) return {kNaN, kNaN};
  std::ptrdiff_t k00 = NodeOffset(i, j), k10, k01, k11;
  if ((i & (kTile - 1)) != kTile - 1 && (j & (kTile - 1)) != kTile - 1) {
    // All four nodes in one tile (31 cells in 32): one tile lookup.
    if (k00 < 0) return {kNaN, kNaN};
    k10 = k00 + kTile;
    k01 = k00 + 1;
    k11 = k00 + kTile + 1;
  } else {
    k10 = NodeOffset(i + 1, j);
    k01 = NodeOffset(i, j + 1);
    k11 = NodeOffset(i + 1, j + 1);
    if (k00 < 0 || k10 < 0 || k01 < 0 || k11 < 0) return {kNaN, kNaN};
  }
  const auto blend = [&](const std::vector<float>& f) {
    const double f00 = f[static_cast<std::size_t>(k00)], f10 = f[static_cast<std::size_t>(k10)],
                 f01 = f[static_cast<std::size_t>(k01)], f11 = f[static_cast<std::size_t>(k11)];
    return (1.0 - u) * ((1.0 - v) * f00 + v * f01) + u * ((1.0 - v) * f10 + v * f11);
  };
  // A NaN corner (a node off the road in an allocated tile) makes both NaN.
  const double height = blend(tile_heights_);
  return {height, std::isnan(height) ? kNaN : blend(tile_beyond_)};
}

double RoadSurfaceGrid::HeightAt(double x, double y) const {
  std::size_t i = 0, j = 0;
  double u = 0.0, v = 0.0;
  if (!Locate(x, y, i, j, u, v)) return std::numeric_limits<double>::quiet_NaN();
  const double h00 = Node(i, j), h10 = Node(i + 1, j), h01 = Node(i, j + 1),
               h11 = Node(i + 1, j + 1);
  // Any NaN corner makes the result NaN: the point is at or beyond the road's edge.
  return (1.0 - u) * ((1.0 - v) * h00 + v * h01) + u * ((1.0 - v) * h10 + v * h11);
}

}  // namespace slipstream
