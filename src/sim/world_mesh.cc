#include "sim/world_mesh.h"

#include <cmath>
#include <vector>

#include "geometry/angles.h"

namespace slipstream {
namespace {

// Per knot: whether its left (or right) limit point lies on the other pass's road at a
// crossing, where the road of one pass runs under (or over) the other and has no wall across it.
std::vector<bool> OnOtherPass(const Track& track, bool left) {
  std::vector<bool> open(track.NumKnots(), false);
  for (const TrackCrossing& c : track.crossings()) {
    for (std::size_t k = 0; k < track.NumKnots(); ++k) {
      const double s = track.KnotS(k);
      const auto near = [&](double at) {
        return std::abs(PeriodicDifference(s, at, track.Length())) <= c.radius;
      };
      if (!near(c.s_first) && !near(c.s_second)) continue;
      const double other = near(c.s_first) ? c.s_second : c.s_first;
      const double d = left ? track.profile().width_left[k] : -track.profile().width_right[k];
      const FrenetPoint f = track.ToFrenet(track.ToMap(s, d), other);
      if (!track.SamePass(f.s, s) && track.Contains(f)) open[k] = true;
    }
  }
  return open;
}

void AddQuad(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
             SurfaceKind kind) {
  mesh.triangles.push_back({a, b, c});
  mesh.triangles.push_back({a, c, d});
  mesh.kinds.push_back(kind);
  mesh.kinds.push_back(kind);
}

}  // namespace

TriangleMesh BuildWorldMesh(const Track& track, const WorldMeshParams& params) {
  TriangleMesh mesh;
  const std::size_t n = track.NumKnots();
  const double inside = track.InsideSign();  // +1: the inside is on the left
  // Per knot, 8 vertices: left edge, right edge, left ground end, right ground end, and the tops of
  // the left and right walls (twice: the wall faces get their own vertices).
  enum : std::uint32_t { kLeft, kRight, kLeftFar, kRightFar, kLeftTop, kRightTop, kPerKnot };
  for (std::size_t k = 0; k < n; ++k) {
    const double s = track.KnotS(k);
    const double wl = track.profile().width_left[k];
    const double wr = track.profile().width_right[k];
    const Vec2 left = track.ToMap(s, wl);
    const Vec2 right = track.ToMap(s, -wr);
    const Vec2 left_far = track.ToMap(s, wl + params.ground_margin);
    const Vec2 right_far = track.ToMap(s, -wr - params.ground_margin);
    const double zl = track.SurfaceHeight(s, wl);
    const double zr = track.SurfaceHeight(s, -wr);
    const double left_wall = inside > 0 ? params.inner_wall_height : params.outer_wall_height;
    const double right_wall = inside > 0 ? params.outer_wall_height : params.inner_wall_height;
    mesh.vertices.push_back({left.x, left.y, zl});
    mesh.vertices.push_back({right.x, right.y, zr});
    mesh.vertices.push_back({left_far.x, left_far.y, zl});
    mesh.vertices.push_back({right_far.x, right_far.y, zr});
    mesh.vertices.push_back({left.x, left.y, zl + left_wall});
    mesh.vertices.push_back({right.x, right.y, zr + right_wall});
  }
  const std::vector<bool> left_open = OnOtherPass(track, true);
  const std::vector<bool> right_open = OnOtherPass(track, false);
  for (std::size_t k = 0; k < n; ++k) {
    const auto a = static_cast<std::uint32_t>(k * kPerKnot);
    const auto b = static_cast<std::uint32_t>(((k + 1) % n) * kPerKnot);
    AddQuad(mesh, a + kLeft, a + kRight, b + kRight, b + kLeft, SurfaceKind::kRoad);
    AddQuad(mesh, a + kLeft, b + kLeft, b + kLeftFar, a + kLeftFar, SurfaceKind::kGround);
    AddQuad(mesh, a + kRight, a + kRightFar, b + kRightFar, b + kRight, SurfaceKind::kGround);
    const std::size_t next = (k + 1) % n;
    const bool left_wall =
        (inside > 0 ? params.inner_wall_height : params.outer_wall_height) > 0.0 && !left_open[k] &&
        !left_open[next];
    const bool right_wall =
        (inside > 0 ? params.outer_wall_height : params.inner_wall_height) > 0.0 &&
        !right_open[k] && !right_open[next];
    if (left_wall)
      AddQuad(mesh, a + kLeft, b + kLeft, b + kLeftTop, a + kLeftTop, SurfaceKind::kWall);
    if (right_wall)
      AddQuad(mesh, a + kRight, a + kRightTop, b + kRightTop, b + kRight, SurfaceKind::kWall);
  }
  return mesh;
}

}  // namespace slipstream
