#include "perception/map_ground.h"

#include <cmath>

namespace slipstream {
namespace {

Vec3 Normalized(const Vec3& v) {
  const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return {v.x / n, v.y / n, v.z / n};
}

}  // namespace

std::string Validate(const MapGroundParams& p) {
  if (!(p.tolerance > 0.0 && p.tolerance <= 2.0)) return "tolerance: must be in (0, 2] m";
  if (!(p.cell >= 0.05 && p.cell <= 5.0)) return "cell: must be in [0.05, 5] m";
  if (!(p.margin >= 0.0 && p.margin <= 20.0)) return "margin: must be in [0, 20] m";
  if (std::string e = Validate(p.faces); !e.empty()) return "faces." + e;
  return "";
}

RoadFrame BaseOnRoad(const Track& track, const Pose2& ego, const FrenetPoint& ego_frenet) {
  const double s = ego_frenet.s;
  const double heading = track.Heading(s);
  const Vec3 tangent{std::cos(heading), std::sin(heading), 0.0};
  const Vec3 normal{-tangent.y, tangent.x, 0.0};
  // z = E(s) + d tan(b(s)): slopes `grade` along the tangent and tan(b) along the normal, so the
  // surface's upward normal is (−grade t − tan(b) n + ẑ), normalized.
  const double grade = track.Grade(s), tan_b = std::tan(track.Banking(s));
  RoadFrame f;
  f.up = Normalized(
      {-grade * tangent.x - tan_b * normal.x, -grade * tangent.y - tan_b * normal.y, 1.0});
  const Vec3 yaw{std::cos(ego.yaw), std::sin(ego.yaw), 0.0};
  const double along_up = yaw.x * f.up.x + yaw.y * f.up.y + yaw.z * f.up.z;
  f.forward =
      Normalized({yaw.x - along_up * f.up.x, yaw.y - along_up * f.up.y, yaw.z - along_up * f.up.z});
  f.left = {f.up.y * f.forward.z - f.up.z * f.forward.y,
            f.up.z * f.forward.x - f.up.x * f.forward.z,
            f.up.x * f.forward.y - f.up.y * f.forward.x};
  f.origin = {ego.x, ego.y, track.SurfaceHeight(s, ego_frenet.d)};
  return f;
}

std::size_t ClassifyMapGround(std::span<const Vec3> points_base, const RoadFrame& T_map_base,
                              const RoadSurfaceGrid& road, const MapGroundParams& params,
                              std::vector<std::uint8_t>& is_ground) {
  std::size_t on_map = 0;
  for (std::size_t i = 0; i < points_base.size(); ++i) {
    const Vec3 p = T_map_base.ToMap(points_base[i]);
    const double h = road.HeightAt(p.x, p.y);
    if (std::isnan(h)) continue;
    ++on_map;
    is_ground[i] = p.z - h <= params.tolerance ? 1 : 0;
  }
  return on_map;
}

}  // namespace slipstream
