#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "geometry/vec3.h"
#include "msgs/point_cloud.h"
#include "perception/crop_box.h"
#include "perception/lane_classifier.h"
#include "perception/lane_occupancy.h"
#include "perception/map_ground.h"
#include "perception/object_detector.h"
#include "perception/object_tracker.h"
#include "perception/ray_ground_classifier.h"
#include "perception/road_faces.h"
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

/// Lane occupancy from tracks (lanes.method tracks).
struct TrackOccupancyParams {
  /// s: a lane is occupied by a track whose footprint is in it now or at any time up to this far
  /// ahead (constant speed relative to the ego, PredictObject's lateral rule), at 0.1 s steps.
  double lookahead_time = 0.5;
  /// m: a track's footprint is in a lane when its centre is within this plus half the car's
  /// width of the lane's line (the paper's classifier radius, lanes.radius, by default).
  double lane_half_width = 1.4;
  /// The count a lane reports per track in it, for the lane selector's point thresholds
  /// (planning.selector.occupied_above): a tracked car, seen or coasting, is always "occupied".
  int count_per_track = 100;
  /// true: a tentative track matched in this scan occupies its lane too (and is followed), so a
  /// car counts from its first detection rather than from its confirmation (tracker.confirm_hits,
  /// a rule for the speeds the planner reads). Training race, map ground: occupancy recall 0.861 →
  /// 0.889 (competition), 0.977 → 0.995 (vlp32, os128), precision unchanged; but the paper's lane
  /// rules race no better on it (seeds 1–100: 13 clean against 16, 53 contacts against 60, median
  /// time over the free lap 1.1071 against 1.0876), so off by default
  /// (docs/experiments/tracking.md, seventh pass).
  bool tentative = false;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("lookahead_time", lookahead_time);
    a.Visit("lane_half_width", lane_half_width);
    a.Visit("count_per_track", count_per_track);
    a.Visit("tentative", tentative);
  }
};

std::string Validate(const TrackOccupancyParams& params);

struct PerceptionParams {
  /// ray: the paper's ray-ground filter; map: the map's road surface, the ray filter off the map.
  GroundMethod ground_method = GroundMethod::kRay;
  RayGroundParams ground;
  MapGroundParams map_ground;
  LaneClassifierParams lanes;
  OccupancyParams occupancy;
  SensorToBase sensor;
  /// The cars (lanes.method tracks; perception-eval always): detections of the non-ground points
  /// over the road, tracked, predicted, and the lanes' occupancy from them.
  DetectorParams detector;
  TrackerParams tracker;
  PredictionParams prediction;
  TrackOccupancyParams track_occupancy;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("ground_method", ground_method, kGroundMethodNames);
    a.Visit("ground", ground);
    a.Visit("map_ground", map_ground);
    a.Visit("lanes", lanes);
    a.Visit("occupancy", occupancy);
    a.Visit("sensor", sensor);
    a.Visit("detector", detector);
    a.Visit("tracker", tracker);
    a.Visit("prediction", prediction);
    a.Visit("track_occupancy", track_occupancy);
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
  int on_map = 0;      ///< points over the road grid (ground_method map), labelled from it
  int cropped = 0;     ///< non-ground points inside the crop box
  int detections = 0;  ///< cars detected (lanes.method tracks)
  int tracks = 0;      ///< confirmed tracks (lanes.method tracks)
  TrackerUpdate tracker;
  /// m, per lane (LaneId), lanes.method tracks: the rear of the nearest tracked car ahead in the
  /// lane, in the base frame's x; +inf when none.
  std::array<double, 3> nearest_track_ahead{INFINITY, INFINITY, INFINITY};
};

/// The paper's perception, scan by scan: ray-ground filter (or the map's road surface) → crop box
/// for the ego's lane → lane classification → occupancy with hysteresis. Stateful only in what the
/// method remembers (the last occupancy, search hints); buffers are reused, so a scan allocates
/// nothing after the first.
class PerceptionPipeline {
 public:
  PerceptionPipeline(const Track& track, LaneLayout layout, const PerceptionParams& params);
  // The detector points into road_.
  PerceptionPipeline(const PerceptionPipeline&) = delete;
  PerceptionPipeline& operator=(const PerceptionPipeline&) = delete;

  /// `crop_lane` picks the crop box (the lane the ego is driving in; the center on the optimized
  /// line). `ego_speed` (m/s, odometry) seeds new tracks' speed and the occupancy lookahead
  /// (lanes.method tracks; unused otherwise).
  PerceptionResult Process(const msgs::PointCloud& cloud, const Pose2& ego, LaneId crop_lane,
                           double ego_speed = 0.0);

  /// The last scan's intermediate results, for logs and evaluation.
  const std::vector<Vec3>& points_base() const { return points_base_; }
  const std::vector<std::uint8_t>& is_ground() const { return is_ground_; }
  const std::vector<std::uint32_t>& cropped_indices() const { return cropped_indices_; }
  /// One flag per point (1: a face in front of the road, map_ground.faces); empty when off.
  std::span<const std::uint8_t> face_flags() const { return face_flags_; }
  /// Per cropped point, the lanes (bit LaneId) it counts for. With lanes.method tracks the lanes
  /// come from the tracks and nothing in the pipeline needs the points' lanes: the mask is
  /// classified on first use (the logs, the evaluation), not in every Process.
  const std::vector<std::uint8_t>& lane_mask() const;
  /// lanes.method tracks: the last scan's detections and the confirmed tracks at its stamp; the
  /// tracks whose footprints made the lanes' occupancy (tentative ones too, per
  /// track_occupancy.tentative).
  const std::vector<Detection>& detections() const { return detections_; }
  const std::vector<TrackedObject>& tracked() const { return tracked_; }
  const std::vector<TrackedObject>& occupants() const {
    return params_.track_occupancy.tentative ? occupants_ : tracked_;
  }
  const ObjectTracker* tracker() const { return tracker_ ? &*tracker_ : nullptr; }
  const PerceptionParams& params() const { return params_; }

 private:
  void TrackScan(const msgs::PointCloud& cloud, const Pose2& ego, const FrenetPoint& ego_frenet,
                 const CropBox& box, double ego_speed, PerceptionResult& result);

  PerceptionParams params_;
  double inside_sign_;
  const Track* track_;
  RayGroundClassifier ground_;
  RoadSurfaceGrid road_;  // built for ground_method map only
  // Mutable for lane_mask(): classifying the last scan's cropped points on first use changes
  // only the classifier's search hints and buffers.
  mutable LaneClassifier lanes_;
  LaneOccupancy occupancy_;
  std::vector<Vec3> points_sensor_;
  std::vector<Vec3> points_base_;
  std::vector<std::uint8_t> is_ground_;
  std::vector<std::uint32_t> ray_begin_;
  std::vector<std::uint16_t> rings_;
  RoadFaceFinder faces_;  // map_ground.faces; empty flags when off or the scan is unstructured
  std::span<const std::uint8_t> face_flags_;
  std::vector<std::uint32_t> cropped_indices_;
  std::vector<Vec3> cropped_;
  mutable std::vector<std::uint8_t> lane_mask_;
  mutable bool lane_mask_pending_ = false;  // lane_mask_ not yet classified for the last scan
  Pose2 last_ego_;
  double ego_s_hint_ = 0.0;
  // lanes.method tracks only.
  std::optional<ObjectDetector> detector_;
  std::optional<ObjectTracker> tracker_;
  std::vector<float> times_;
  std::vector<Detection> detections_;
  std::vector<TrackedObject> tracked_;
  std::vector<TrackedObject>
      occupants_;  // track_occupancy.tentative: tracked_ and the tentative tracks seen now
};

}  // namespace slipstream
