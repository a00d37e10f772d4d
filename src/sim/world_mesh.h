#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/vec3.h"
#include "track/track.h"

namespace slipstream {

/// What a triangle of the world is, for the LiDAR's ground truth.
enum class SurfaceKind : std::uint8_t { kRoad = 0, kGround = 1, kWall = 2 };

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<SurfaceKind> kinds;  ///< one per triangle
};

struct WorldMeshParams {
  double outer_wall_height =
      1.2;  ///< m; the outer wall (IMS's SAFER barrier), at the outside limit
  double inner_wall_height = 1.0;  ///< m; the inner wall, at the inside limit; 0 = none
  double ground_margin = 40.0;     ///< m of flat ground beyond each limit (behind the walls)
};

/// The static world the LiDAR sees: the track surface between the limits (banked: its height across
/// the track follows Track::SurfaceHeight), flat ground beyond both edges, and walls along the
/// edges. One quad per centerline knot interval, so 1 m resolution along the track. Where a circuit
/// crosses itself (a bridge) the walls stop where each pass meets the other's road; both roads are
/// at the heights their profiles give them (a flat TUM track puts both passes at z = 0, so the
/// LiDAR sees the crossing as a level junction).
TriangleMesh BuildWorldMesh(const Track& track, const WorldMeshParams& params = {});

}  // namespace slipstream
