#include "perception/pipeline.h"

#include <algorithm>
#include <cmath>

#include "geometry/angles.h"

namespace slipstream {

std::string Validate(const TrackOccupancyParams& p) {
  if (!(std::isfinite(p.lookahead_time) && p.lookahead_time >= 0.0 && p.lookahead_time <= 10.0))
    return "lookahead_time: must be in [0, 10] s";
  if (!(std::isfinite(p.lane_half_width) && p.lane_half_width > 0.0 && p.lane_half_width <= 10.0))
    return "lane_half_width: must be in (0, 10] m";
  if (p.count_per_track < 1 || p.count_per_track > 1000000)
    return "count_per_track: must be in [1, 1000000]";
  return "";
}

std::string Validate(const PerceptionParams& p) {
  if (p.ground_method == GroundMethod::kAuto) {
    return "ground_method: auto is not a method the pipeline runs; give ray or map (a race picks "
           "one by its strategy)";
  }
  if (std::string e = Validate(p.ground); !e.empty()) return "ground." + e;
  if (std::string e = Validate(p.map_ground); !e.empty()) return "map_ground." + e;
  if (std::string e = Validate(p.lanes); !e.empty()) return "lanes." + e;
  if (std::string e = Validate(p.occupancy); !e.empty()) return "occupancy." + e;
  if (std::string e = Validate(p.detector); !e.empty()) return "detector." + e;
  if (std::string e = Validate(p.tracker); !e.empty()) return "tracker." + e;
  if (std::string e = Validate(p.prediction); !e.empty()) return "prediction." + e;
  if (std::string e = Validate(p.track_occupancy); !e.empty()) return "track_occupancy." + e;
  return "";
}

PerceptionPipeline::PerceptionPipeline(const Track& track, LaneLayout layout,
                                       const PerceptionParams& params)
    : params_(params),
      inside_sign_(track.InsideSign()),
      track_(&track),
      ground_(params.ground),
      road_(params.ground_method == GroundMethod::kMap || params.lanes.method == LaneMethod::kTracks
                ? RoadSurfaceGrid(track, params.map_ground.cell, params.map_ground.margin)
                : RoadSurfaceGrid()),
      lanes_(track, std::move(layout), params.lanes),
      faces_(params.map_ground.faces) {
  if (params.lanes.method == LaneMethod::kTracks) {
    detector_.emplace(track, road_, params.detector);
    tracker_.emplace(track, params.tracker);
  }
}

PerceptionResult PerceptionPipeline::Process(const msgs::PointCloud& cloud, const Pose2& ego,
                                             LaneId crop_lane, double ego_speed) {
  const std::size_t n = cloud.points.size();
  points_sensor_.resize(n);
  points_base_.resize(n);
  const SensorToBase& m = params_.sensor;
  // A spinning LiDAR's cloud comes column by column (non-decreasing firing time): its columns are
  // the rays, and the azimuth binning can be skipped. Found in the same pass as the conversion.
  ray_begin_.clear();
  bool structured = true;
  float last_time = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = cloud.points[i];
    points_sensor_[i] = {p.x, p.y, p.z};
    points_base_[i] = {p.x + m.x, p.y + m.y, p.z + m.z};
    if (i == 0 || p.time != last_time) ray_begin_.push_back(static_cast<std::uint32_t>(i));
    structured = structured && (i == 0 || p.time >= last_time);
    last_time = p.time;
  }
  ray_begin_.push_back(static_cast<std::uint32_t>(n));
  if (structured) {
    ground_.ClassifyRays(points_sensor_, ray_begin_, is_ground_);
  } else {
    ground_.Classify(points_sensor_, is_ground_);
  }
  int on_map = 0;
  const bool tracks = params_.lanes.method == LaneMethod::kTracks;
  FrenetPoint ego_frenet;
  if (params_.ground_method == GroundMethod::kMap || tracks) {
    ego_frenet = track_->ToFrenet({ego.x, ego.y}, ego_s_hint_);
    ego_s_hint_ = ego_frenet.s;
  }
  if (params_.ground_method == GroundMethod::kMap) {
    on_map = static_cast<int>(ClassifyMapGround(points_base_, BaseOnRoad(*track_, ego, ego_frenet),
                                                road_, params_.map_ground, is_ground_));
  }
  face_flags_ = {};
  if (params_.ground_method == GroundMethod::kMap && params_.map_ground.faces.min_step > 0.0 &&
      structured) {
    // The rings only the face finder reads: copied here, not in the conversion above.
    rings_.resize(n);
    for (std::size_t i = 0; i < n; ++i) rings_[i] = cloud.points[i].ring;
    face_flags_ = faces_.Find(points_sensor_, rings_, ray_begin_);
    for (std::size_t i = 0; i < n; ++i) is_ground_[i] = is_ground_[i] && !face_flags_[i];
  }
  const CropBox box = PaperCropBox(crop_lane, inside_sign_);
  cropped_indices_.clear();
  cropped_.clear();
  int nonground = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (is_ground_[i]) continue;
    ++nonground;
    if (!box.Contains(points_base_[i])) continue;
    cropped_indices_.push_back(static_cast<std::uint32_t>(i));
    cropped_.push_back(points_base_[i]);
  }
  last_ego_ = ego;
  lane_mask_pending_ = tracks;
  PerceptionResult result;
  if (tracks) {
    TrackScan(cloud, ego, ego_frenet, box, ego_speed, result);
    const LaneOccupancy previous = occupancy_;
    occupancy_.previous_counts = previous.counts;
    occupancy_.counts = result.occupancy.counts;
    occupancy_.occupied = result.occupancy.occupied;
  } else {
    occupancy_ =
        UpdateOccupancy(occupancy_, lanes_.Classify(cropped_, ego, lane_mask_), params_.occupancy);
  }
  result.occupancy = occupancy_;
  result.nearest_lane = lanes_.NearestLane(ego);
  result.points = static_cast<int>(n);
  result.nonground = nonground;
  result.on_map = on_map;
  result.cropped = static_cast<int>(cropped_.size());
  return result;
}

const std::vector<std::uint8_t>& PerceptionPipeline::lane_mask() const {
  if (lane_mask_pending_) {
    lanes_.Classify(cropped_, last_ego_, lane_mask_);
    lane_mask_pending_ = false;
  }
  return lane_mask_;
}

void PerceptionPipeline::TrackScan(const msgs::PointCloud& cloud, const Pose2& ego,
                                   const FrenetPoint& ego_frenet, const CropBox& box,
                                   double ego_speed, PerceptionResult& result) {
  const std::size_t n = cloud.points.size();
  times_.resize(n);
  for (std::size_t i = 0; i < n; ++i) times_[i] = cloud.points[i].time;
  const RoadFrame T_map_base = BaseOnRoad(*track_, ego, ego_frenet);
  detections_ =
      detector_->Detect(points_base_, is_ground_, T_map_base, ego_frenet.s, times_, face_flags_);
  const SensorToBase& m = params_.sensor;
  const Vec2 sensor_map = T_map_base.ToMap({m.x, m.y, m.z}).xy();
  result.tracker = tracker_->Update(detections_, cloud.stamp, sensor_map, ego_speed, n > 0,
                                    detector_->candidates_map());
  tracked_ = tracker_->ConfirmedAt(cloud.stamp);
  result.detections = static_cast<int>(detections_.size());
  result.tracks = static_cast<int>(tracked_.size());

  // A lane is occupied by a track in the crop box now whose footprint is in the lane now or
  // within the lookahead (relative to the ego at its speed), inside the lanes' window along s.
  const TrackOccupancyParams& o = params_.track_occupancy;
  const LaneLayout& layout = lanes_.layout();
  const double behind = params_.lanes.samples_behind * layout.spacing;
  const double ahead = params_.lanes.samples_ahead * layout.spacing;
  const double reach = o.lane_half_width + 0.5 * params_.tracker.car_width;
  const double c = std::cos(ego.yaw), sn = std::sin(ego.yaw);
  const double length = track_->Length();
  std::array<int, 3> counts{};
  constexpr double kStep = 0.1;
  const int steps = static_cast<int>(std::floor(o.lookahead_time / kStep + 1e-9));
  const double lane_change_rate = params_.prediction.lane_change_rate;
  // Without tentative tracks the occupants are the confirmed ones: no copy per scan.
  if (o.tentative) {
    occupants_ = tracked_;
    for (const TrackedObject& t : tracker_->tracks()) {
      if (!t.confirmed && t.SeenInLastScan()) occupants_.push_back(t);
    }
  }
  for (const TrackedObject& t : occupants()) {
    const Vec2 rel = t.box.center - Vec2{ego.x, ego.y};
    const Vec3 center_base{c * rel.x + sn * rel.y, -sn * rel.x + c * rel.y,
                           0.5 * (box.min_z + box.max_z)};
    if (!box.Contains(center_base)) continue;
    const double ds0 = PeriodicDifference(t.s.x, ego_frenet.s, length);
    const bool lane_change = std::abs(t.d.v) > lane_change_rate;
    std::array<bool, 3> in{};
    for (int k = 0; k <= steps; ++k) {
      const double tau = k * kStep;
      const double ds = ds0 + (t.s.v - ego_speed) * tau;
      if (ds < -behind || ds > ahead) continue;
      const double d = lane_change ? t.d.x + t.d.v * tau : t.d.x;
      for (std::size_t l = 0; l < 3; ++l) in[l] = in[l] || std::abs(d - layout.offsets[l]) <= reach;
    }
    for (std::size_t l = 0; l < 3; ++l) {
      if (!in[l]) continue;
      counts[l] += o.count_per_track;
      // The car's rear, ahead of base_link, for the gap keeping.
      const double rear = center_base.x - 0.5 * params_.tracker.car_length;
      if (center_base.x > 0.0 && std::abs(t.d.x - layout.offsets[l]) <= reach)
        result.nearest_track_ahead[l] =
            std::min(result.nearest_track_ahead[l], std::max(rear, 0.0));
    }
  }
  result.occupancy.counts = counts;
  for (std::size_t l = 0; l < 3; ++l) result.occupancy.occupied[l] = counts[l] > 0;
}

}  // namespace slipstream
