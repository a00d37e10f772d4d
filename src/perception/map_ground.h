#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/enum_names.h"
#include "geometry/pose2.h"
#include "geometry/vec3.h"
#include "perception/road_faces.h"
#include "perception/road_surface.h"
#include "track/track.h"

namespace slipstream {

enum class GroundMethod {
  /// Autoware.Auto's ray-ground filter alone (the paper's stack): a plane under the sensor, cones
  /// along each ray. Banked road seen across the car rises out of its global cone.
  kRay,
  /// The map's road surface: a point on the road within `map_ground.tolerance` of its surface (or
  /// below it) is ground; points off the map keep the ray filter's label.
  kMap,
  /// Not a method: whoever builds the pipeline picks one (a race: RacePerception in
  /// race/race_config.h, by the strategy). Validate(PerceptionParams) refuses it.
  kAuto,
};
inline constexpr EnumNames<GroundMethod, 3> kGroundMethodNames{
    {{GroundMethod::kRay, "ray"}, {GroundMethod::kMap, "map"}, {GroundMethod::kAuto, "auto"}}};

struct MapGroundParams {
  /// m a point may be above the road surface and still be road: the surface's modelling error
  /// (the map's banking and elevation against the real road), the sensor's pose error at range
  /// (the car's attitude is the road's, not measured) and the range noise. 0.1 m: perception-eval
  /// on the training race labels fewer car points as road than at 0.2 m with every preset and
  /// leaves no more road as obstacles, vlp32's 3 cm range noise included
  /// (docs/experiments/map-ground.md).
  double tolerance = 0.1;
  double cell = 0.5;    ///< m between the road grid's nodes
  double margin = 0.5;  ///< m beyond the track limits the road's surface is continued
  /// Returns within the tolerance that stand in front of the road along their laser (a car's
  /// bottom at range; perception/road_faces.h) are not ground, and the detector keeps them
  /// whatever their height. Seeds 1–10 of `scenario generate` (competition sensor): MOTA min /
  /// mean 0.762 / 0.845 → 0.790 / 0.861, occupancy recall 0.850 / 0.938 → 0.926 / 0.957; the
  /// cars it adds are the worst located (docs/experiments/tracking.md, "Eleventh pass").
  RoadFaceParams faces;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("tolerance", tolerance);
    a.Visit("cell", cell);
    a.Visit("margin", margin);
    a.Visit("faces", faces);
  }
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const MapGroundParams& params);

/// base_link on the road: its origin on the road surface under the ego, its axes those of a car
/// standing on the surface (up: the surface's normal from the map's banking and grade; forward:
/// the ego's yaw turned into the surface's plane; left = up × forward). The stack measures no
/// attitude: on a banked oval the road's is the car's to within its suspension's roll.
struct RoadFrame {
  Vec3 origin, forward, left, up;

  Vec3 ToMap(const Vec3& p_base) const {
    return {origin.x + p_base.x * forward.x + p_base.y * left.x + p_base.z * up.x,
            origin.y + p_base.x * forward.y + p_base.y * left.y + p_base.z * up.y,
            origin.z + p_base.x * forward.z + p_base.y * left.z + p_base.z * up.z};
  }
};

/// The frame at `ego` (map x, y, yaw), on the track at `ego_frenet` (its projection).
RoadFrame BaseOnRoad(const Track& track, const Pose2& ego, const FrenetPoint& ego_frenet);

/// Relabels the points of `points_base` that lie over the road: ground (1) when at most
/// `tolerance` above the surface, else not (0). Points off the grid keep their `is_ground` label
/// (the fallback's). Returns how many points were on the map.
std::size_t ClassifyMapGround(std::span<const Vec3> points_base, const RoadFrame& T_map_base,
                              const RoadSurfaceGrid& road, const MapGroundParams& params,
                              std::vector<std::uint8_t>& is_ground);

}  // namespace slipstream
