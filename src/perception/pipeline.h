#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/vec3.h"
#include "msgs/point_cloud.h"
#include "perception/crop_box.h"
#include "perception/lane_classifier.h"
#include "perception/lane_occupancy.h"
#include "perception/map_ground.h"
#include "perception/ray_ground_classifier.h"
#include "perception/road_surface.h"
#include "track/track.h"

namespace slipstream {

/// Where the sensor is on the car: base_link ← sensor (translation; the sensor is not tilted).
struct SensorToBase {
  double x = 1.31, y = -0.022, z = 0.7095;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("x", x);
    a.Visit("y", y);
    a.Visit("z", z);
  }
};

struct PerceptionParams {
  /// ray: the paper's ray-ground filter; map: the map's road surface, the ray filter off the map.
  GroundMethod ground_method = GroundMethod::kRay;
  RayGroundParams ground;
  MapGroundParams map_ground;
  LaneClassifierParams lanes;
  OccupancyParams occupancy;
  SensorToBase sensor;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("ground_method", ground_method, kGroundMethodNames);
    a.Visit("ground", ground);
    a.Visit("map_ground", map_ground);
    a.Visit("lanes", lanes);
    a.Visit("occupancy", occupancy);
    a.Visit("sensor", sensor);
  }
};

/// Empty when valid, else "FIELD: RULE" (the field path names the struct:
/// ground.max_local_slope_deg).
std::string Validate(const PerceptionParams& params);

struct PerceptionResult {
  LaneOccupancy occupancy;
  LaneId nearest_lane = LaneId::kCenter;  ///< the lane nearest the ego
  int points = 0;
  int nonground = 0;
  int on_map = 0;   ///< points over the road grid (ground_method map), labelled from it
  int cropped = 0;  ///< non-ground points inside the crop box
};

/// The paper's perception, scan by scan: ray-ground filter (or the map's road surface) → crop box
/// for the ego's lane → lane classification → occupancy with hysteresis. Stateful only in what the
/// method remembers (the last occupancy, search hints); buffers are reused, so a scan allocates
/// nothing after the first.
class PerceptionPipeline {
 public:
  PerceptionPipeline(const Track& track, LaneLayout layout, const PerceptionParams& params);

  /// `crop_lane` picks the crop box (the lane the ego is driving in; the center on the optimized
  /// line).
  PerceptionResult Process(const msgs::PointCloud& cloud, const Pose2& ego, LaneId crop_lane);

  /// The last scan's intermediate results, for logs and evaluation.
  const std::vector<Vec3>& points_base() const { return points_base_; }
  const std::vector<std::uint8_t>& is_ground() const { return is_ground_; }
  const std::vector<std::uint32_t>& cropped_indices() const { return cropped_indices_; }
  const std::vector<std::uint8_t>& lane_mask() const { return lane_mask_; }  ///< per cropped point

 private:
  PerceptionParams params_;
  double inside_sign_;
  const Track* track_;
  RayGroundClassifier ground_;
  RoadSurfaceGrid road_;  // built for ground_method map only
  LaneClassifier lanes_;
  LaneOccupancy occupancy_;
  std::vector<Vec3> points_sensor_;
  std::vector<Vec3> points_base_;
  std::vector<std::uint8_t> is_ground_;
  std::vector<std::uint32_t> ray_begin_;
  std::vector<std::uint32_t> cropped_indices_;
  std::vector<Vec3> cropped_;
  std::vector<std::uint8_t> lane_mask_;
  double ego_s_hint_ = 0.0;
};

}  // namespace slipstream
