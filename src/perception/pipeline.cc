#include "perception/pipeline.h"

namespace slipstream {

std::string Validate(const PerceptionParams& p) {
  if (std::string e = Validate(p.ground); !e.empty()) return "ground." + e;
  if (std::string e = Validate(p.map_ground); !e.empty()) return "map_ground." + e;
  if (std::string e = Validate(p.lanes); !e.empty()) return "lanes." + e;
  if (std::string e = Validate(p.occupancy); !e.empty()) return "occupancy." + e;
  return "";
}

PerceptionPipeline::PerceptionPipeline(const Track& track, LaneLayout layout,
                                       const PerceptionParams& params)
    : params_(params),
      inside_sign_(track.InsideSign()),
      track_(&track),
      ground_(params.ground),
      road_(params.ground_method == GroundMethod::kMap
                ? RoadSurfaceGrid(track, params.map_ground.cell, params.map_ground.margin)
                : RoadSurfaceGrid()),
      lanes_(track, std::move(layout), params.lanes) {}

PerceptionResult PerceptionPipeline::Process(const msgs::PointCloud& cloud, const Pose2& ego,
                                             LaneId crop_lane) {
  const std::size_t n = cloud.points.size();
  points_sensor_.resize(n);
  points_base_.resize(n);
  const SensorToBase& m = params_.sensor;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = cloud.points[i];
    points_sensor_[i] = {p.x, p.y, p.z};
    points_base_[i] = {p.x + m.x, p.y + m.y, p.z + m.z};
  }
  // A spinning LiDAR's cloud comes column by column (non-decreasing firing time): its columns are
  // the rays, and the azimuth binning can be skipped.
  ray_begin_.clear();
  bool structured = true;
  for (std::size_t i = 0; i < n && structured; ++i) {
    if (i == 0 || cloud.points[i].time != cloud.points[i - 1].time)
      ray_begin_.push_back(static_cast<std::uint32_t>(i));
    structured = i == 0 || cloud.points[i].time >= cloud.points[i - 1].time;
  }
  ray_begin_.push_back(static_cast<std::uint32_t>(n));
  if (structured) {
    ground_.ClassifyRays(points_sensor_, ray_begin_, is_ground_);
  } else {
    ground_.Classify(points_sensor_, is_ground_);
  }
  int on_map = 0;
  if (params_.ground_method == GroundMethod::kMap) {
    const FrenetPoint ego_frenet = track_->ToFrenet({ego.x, ego.y}, ego_s_hint_);
    ego_s_hint_ = ego_frenet.s;
    on_map = static_cast<int>(ClassifyMapGround(points_base_, BaseOnRoad(*track_, ego, ego_frenet),
                                                road_, params_.map_ground, is_ground_));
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
  const std::array<int, 3> counts = lanes_.Classify(cropped_, ego, lane_mask_);
  occupancy_ = UpdateOccupancy(occupancy_, counts, params_.occupancy);
  PerceptionResult result;
  result.occupancy = occupancy_;
  result.nearest_lane = lanes_.NearestLane(ego);
  result.points = static_cast<int>(n);
  result.nonground = nonground;
  result.on_map = on_map;
  result.cropped = static_cast<int>(cropped_.size());
  return result;
}

}  // namespace slipstream
