#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "geometry/vec2.h"
#include "geometry/vec3.h"
#include "perception/euclidean_cluster.h"
#include "perception/map_ground.h"
#include "perception/road_surface.h"
#include "track/track.h"

namespace slipstream {

struct DetectorParams {
  /// Euclidean clustering of the non-ground points on the road. Two points make a cluster: the
  /// 16-laser sensor puts two or three on a car 40–60 m ahead. The tracker births from them
  /// (tracker.birth_min_points) and trusts their lateral offset less (tracker.sparse_points;
  /// docs/experiments/tracking.md, "Ninth pass" and "Tenth pass").
  ClusterParams cluster{.min_points = 2};
  /// m a point must be above the map's road surface to be clustered at all. The ray-ground
  /// filter labels much of IMS's banked road as non-ground (its 0.3 m global height is exceeded
  /// across a 9-12 deg bank); those points would grow clusters of road that cost the clustering
  /// most of its time and pull the boxes' fits. Within this of the surface a point is road
  /// whatever the ground labelling said (the map ground's own tolerance, map_ground.tolerance).
  double min_height = 0.1;
  /// m: a cluster whose highest point is lower over the road is debris; higher than max_top, not
  /// a race car. Low, because the 16-laser sensor puts 1–4 points low on a car 40–60 m ahead
  /// (0.3 lost them: MOTA 0.574 → 0.649 with 0.15 on the training race, map ground,
  /// docs/experiments/tracking.md), and the road itself is gone below min_height already.
  double min_top = 0.15, max_top = 2.5;
  /// m: the largest box a car can be; longer or wider clusters are walls or merged cars.
  double max_length = 6.5, max_width = 3.5;
  /// m: the smallest extent a cluster's larger side may have: a car shows a face of 1.9 m or more
  /// (a few columns of points even at 100 m); a wall's post or a column of points on a wall does
  /// not.
  double min_extent = 0.4;
  /// m: the size a box takes along an axis the sensor sees only one face of (a car seen from
  /// behind shows its width, not its length): the competition's cars (docs/simulator.md).
  double prior_length = 4.9, prior_width = 1.9;
  /// m: a cluster with at least wall_share of its points within this of a track limit (or
  /// beyond it) lies along the limit: the wall's foot or the apron, seen from an ego near the
  /// edge, and it moves with the ego like a car would. The cars race inside the lanes.
  double wall_band = 0.5, wall_share = 0.5;
  /// deg around the track's heading that the L-shape fit searches, at heading_step_deg: cars
  /// drive along the track.
  double heading_window_deg = 25.0, heading_step_deg = 1.0;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("cluster_tolerance", cluster.tolerance);
    a.Visit("min_points", cluster.min_points);
    a.Visit("min_height", min_height);
    a.Visit("min_top", min_top);
    a.Visit("max_top", max_top);
    a.Visit("max_length", max_length);
    a.Visit("max_width", max_width);
    a.Visit("min_extent", min_extent);
    a.Visit("prior_length", prior_length);
    a.Visit("prior_width", prior_width);
    a.Visit("wall_band", wall_band);
    a.Visit("wall_share", wall_share);
    a.Visit("heading_window_deg", heading_window_deg);
    a.Visit("heading_step_deg", heading_step_deg);
  }
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const DetectorParams& params);

/// An oriented box fitted to points in the plane.
struct BoxFit {
  Vec2 center;
  double heading = 0.0;  ///< rad, the length axis (the one nearest the prior heading)
  double length = 0.0, width = 0.0;
  /// The points' own extent along each axis; where it is shorter than the prior the box is the
  /// prior's size, grown away from the sensor (the face it saw is the near one).
  double seen_length = 0.0, seen_width = 0.0;
};

/// L-shape fitting by the closeness criterion (Zhang, Xu, Dolan, Yue 2017, "Efficient L-shape
/// fitting for vehicle detection using laser scanners", Algorithm 2 and eq. 5 with d0 = 0.01 m):
/// over headings within the window around `heading_prior`, the rectangle whose edges the points
/// lie closest to. `sensor` (same frame) decides which way a one-face box grows. `points` not
/// empty.
BoxFit FitLShape(std::span<const Vec2> points, double heading_prior, const Vec2& sensor,
                 const DetectorParams& params);

/// A car seen in one scan.
struct Detection {
  BoxFit box;        ///< in the map frame
  double top = 0.0;  ///< m, its highest point over the road
  int points = 0;
  double s = 0.0, d = 0.0;  ///< Frenet of the centre
  /// s after the scan's stamp: its points' mean firing time (0 when Detect was given no times).
  double time = 0.0;
};

/// Cars in a scan: Euclidean clusters of the non-ground points inside the track limits and at
/// least min_height above the map's road surface, each fitted with an L-shape box in the map frame
/// about the track's heading there; clusters too low, too high or too big for a car are dropped.
/// Buffers are reused across scans.
class ObjectDetector {
 public:
  ObjectDetector(const Track& track, const RoadSurfaceGrid& road, const DetectorParams& params);

  /// `points_base` with their ground labels (the pipeline's), the frame that puts them in the map
  /// and the ego's s (the hint for the Frenet projections); `times` (s after the stamp, one per
  /// point, or empty) dates each detection. `faces` (one per point, or empty) flags returns that
  /// stand in front of the road (RoadFaceFinder): they are clustered whatever their height over
  /// it, and a cluster with one is not debris for min_top. Non-finite points are skipped.
  const std::vector<Detection>& Detect(std::span<const Vec3> points_base,
                                       std::span<const std::uint8_t> is_ground,
                                       const RoadFrame& T_map_base, double ego_s,
                                       std::span<const float> times = {},
                                       std::span<const std::uint8_t> faces = {});
  /// The last scan's candidate points (inside the limits, min_height over the road) in the map
  /// frame: what was clustered.
  const std::vector<Vec2>& candidates_map() const { return candidates_map_; }

 private:
  const Track* track_;
  const RoadSurfaceGrid* road_;
  DetectorParams params_;
  EuclideanClusterer clusterer_;
  std::vector<Vec3> candidates_base_;
  std::vector<Vec2> candidates_map_;
  std::vector<float> over_road_;
  std::vector<float> beyond_limits_;  // m beyond the nearer limit (negative inside)
  std::vector<float> candidate_times_;
  std::vector<std::uint8_t> candidate_faces_;
  std::vector<std::int32_t> labels_;
  std::vector<std::vector<std::uint32_t>> members_;
  std::vector<Vec2> cluster_points_;
  std::vector<Detection> detections_;
};

}  // namespace slipstream
