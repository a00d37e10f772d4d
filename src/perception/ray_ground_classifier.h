#pragma once

#include <bit>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "geometry/vec3.h"

namespace slipstream {

/// Parameters of the ray-ground classifier, with the names and defaults of Autoware.Auto's
/// ray_ground_classifier (DESIGN.md §6). Angles in degrees as there; the points are in the sensor
/// frame (x forward, y left, z up).
struct RayGroundParams {
  double sensor_height_m = 0.368;     ///< height of the sensor above the ground plane
  double max_local_slope_deg = 20.0;  ///< aperture of the local cone (point to point)
  double max_global_slope_deg = 7.0;  ///< aperture of the global cone (from the footprint)
  double nonground_retro_thresh_deg =
      70.0;  ///< steeper than this from the last point: a vertical structure
  double min_height_thresh_m = 0.05;  ///< points this close in height share the last label
  double max_global_height_thresh_m =
      0.3;  ///< never ground above this height over the ground plane
  double max_last_local_ground_thresh_m =
      0.6;  ///< never ground this far above the last ground point
  double max_provisional_ground_distance_m =
      5.0;                    ///< a ground point this close before a vertical structure joins it
  double min_radius_m = 0.5;  ///< points nearer (in the plane) are dropped
  int azimuth_bins = 1800;    ///< rays over 360° (0.2°)

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("sensor_height_m", sensor_height_m);
    a.Visit("max_local_slope_deg", max_local_slope_deg);
    a.Visit("max_global_slope_deg", max_global_slope_deg);
    a.Visit("nonground_retro_thresh_deg", nonground_retro_thresh_deg);
    a.Visit("min_height_thresh_m", min_height_thresh_m);
    a.Visit("max_global_height_thresh_m", max_global_height_thresh_m);
    a.Visit("max_last_local_ground_thresh_m", max_last_local_ground_thresh_m);
    a.Visit("max_provisional_ground_distance_m", max_provisional_ground_distance_m);
    a.Visit("min_radius_m", min_radius_m);
    a.Visit("azimuth_bins", azimuth_bins);
  }
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const RayGroundParams& params);

/// Ground / non-ground classification after Autoware.Auto's ray-ground classifier design: points
/// are binned into azimuth rays (a counting sort on a pseudo-angle, no trigonometry per point),
/// each ray is ordered by planar radius, and scanned outward with two cones — a global cone rooted
/// at the sensor's footprint on the ground and a local cone rooted at the last point:
///  - a point nearly level with the last one (within the local cone or min_height_thresh) takes the
///    last point's label, unless the last was non-ground: then it is ground only inside the global
///    cone;
///  - otherwise, a point rising from the last one steeper than nonground_retro_thresh is a vertical
///    structure: non-ground, and so is the last point if it was ground within
///    max_provisional_ground_distance;
///  - any other point outside the local cone is ground only inside the global cone and radially far
///    from the last point;
///  - ground is capped by max_global_height_thresh and max_last_local_ground_thresh.
/// Buffers are reused across calls: no allocation per scan once warmed up.
class RayGroundClassifier {
 public:
  explicit RayGroundClassifier(const RayGroundParams& params = {});

  /// `is_ground[i]` for every point (resized to points.size()).
  void Classify(std::span<const Vec3> points_sensor, std::vector<std::uint8_t>& is_ground);

  /// The same for a structured cloud whose rays are known (a spinning LiDAR's columns): ray k is
  /// points [ray_begin[k], ray_begin[k + 1]). Skips the azimuth binning.
  void ClassifyRays(std::span<const Vec3> points_sensor, std::span<const std::uint32_t> ray_begin,
                    std::vector<std::uint8_t>& is_ground);

  const RayGroundParams& params() const { return params_; }

 private:
  // A point of a ray as one integer: its planar radius's float bits above its index. A radius is
  // >= 0 (or +inf), and such floats order as their bits do, so the keys order by radius and then
  // by index: the stable order by radius, with one integer compare (through an index array, the
  // os128's 128-point columns cost twice as much; as a float beside the index, 0.1 ms more).
  using RayPoint = std::uint64_t;
  static RayPoint MakeRayPoint(float radius, std::uint32_t index) {
    return std::uint64_t{std::bit_cast<std::uint32_t>(radius)} << 32 | index;
  }
  static float RadiusOf(RayPoint p) {
    return std::bit_cast<float>(static_cast<std::uint32_t>(p >> 32));
  }
  static std::uint32_t IndexOf(RayPoint p) { return static_cast<std::uint32_t>(p); }
  // Sorts the ray by radius and scans it outward.
  void ScanRay(std::span<const Vec3> points, std::span<RayPoint> ray,
               std::vector<std::uint8_t>& is_ground);

  RayGroundParams params_;
  double tan_local_, tan_global_, tan_retro_;
  std::vector<std::uint32_t> bin_of_;     // per point
  std::vector<std::uint32_t> bin_start_;  // counting sort offsets, azimuth_bins + 1
  std::vector<float> radius_;             // per point, planar
  std::vector<RayPoint> ray_points_;      // grouped by ray
};

}  // namespace slipstream
