#include "stack/agent.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "common/input_error.h"
#include "raceline/lap_time_search.h"
#include "track/lane.h"

namespace slipstream {
namespace {

std::size_t Index(EgoLane lane) { return static_cast<std::size_t>(lane); }

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string Validate(const StackParams& p) {
  if (std::string e = Validate(p.perception); !e.empty()) return "perception." + e;
  if (std::string e = Validate(p.selector); !e.empty()) return "selector." + e;
  if (std::string e = Validate(p.publisher); !e.empty()) return "publisher." + e;
  if (std::string e = Validate(p.mpc); !e.empty()) return "mpc." + e;
  if (!(p.lanes.speed_scale > 0.0 && p.lanes.speed_scale <= 1.5)) {
    return "lanes.speed_scale: must be in (0, 1.5]";
  }
  if (!(p.lanes.grip_scale > 0.0 && p.lanes.grip_scale <= 1.5)) {
    return "lanes.grip_scale: must be in (0, 1.5]";
  }
  if (!std::isfinite(p.perception_latency) || p.perception_latency > 10.0) {
    return "perception_latency: must be <= 10 s (negative: measured)";
  }
  if (!(p.control_rate > 0.0 && p.control_rate <= 1000.0)) {
    return "control_rate: must be in (0, 1000] Hz";
  }
  if (!(p.raceline_margin >= 0.0)) return "raceline_margin: must be >= 0 m";
  return {};
}

StackLanes BuildStackLanes(const Track& track, const SpeedProfileParams& limits,
                           double vehicle_width, const StackParams& params) {
  StackLanes out;
  const ThreeLaneOffsets offsets = WinningEntryLaneOffsets();
  out.layout = MakeLaneLayout(track, offsets);
  const std::array<Lane, 3> lanes = MakeThreeLanes(track, offsets);
  const char* names[3] = {"outer", "center", "inner"};
  for (std::size_t i = 0; i < 3; ++i) {
    std::vector<Vec2> points;
    for (const LanePoint& p : lanes[i].Sample(track, 1.0)) points.push_back(p.position);
    out.paths[i] = MakeLanePath(track, names[i], points, limits, params.lanes);
  }
  MinCurvatureOptions line;
  line.vehicle_width = vehicle_width;
  line.safety_margin = params.raceline_margin;
  const LapTimeSearchResult raceline = SearchLapTimeBlend(track, line, limits);
  if (!raceline.ok) throw InputError("optimized line: " + raceline.message);
  out.raceline_solve_time = raceline.solve_time;
  out.paths[3] = MakeLanePath(track, "optimized", raceline.line.points, limits, params.lanes);
  return out;
}

Agent::Agent(const Track& track, const StackLanes& lanes, const StackParams& params)
    : track_(&track),
      lanes_(&lanes),
      params_(params),
      perception_(track, lanes.layout, params.perception),
      mpc_(params.mpc) {
  selector_state_.lane = EgoLane::kOuter;
}

void Agent::OnPointCloud(const msgs::PointCloud& cloud) {
  if (!have_odometry_) return;
  const auto t0 = std::chrono::steady_clock::now();
  const EgoPose2 ego{odometry_.x, odometry_.y, odometry_.yaw};
  const PerceptionResult result = perception_.Process(cloud, ego, selector_state_.lane);
  PerceptionOutput out;
  out.nearest_ahead.fill(INFINITY);
  const auto& points = perception_.points_base();
  const auto& cropped = perception_.cropped_indices();
  const auto& mask = perception_.lane_mask();
  for (std::size_t i = 0; i < cropped.size(); ++i) {
    const Vec3& p = points[cropped[i]];
    if (p.x <= 0.0) continue;
    for (std::size_t lane = 0; lane < 3; ++lane) {
      if (mask[i] & (1u << lane)) out.nearest_ahead[lane] = std::min(out.nearest_ahead[lane], p.x);
    }
  }
  out.record.stamp = cloud.stamp;
  out.record.compute_time = Since(t0);
  if (observer_ != nullptr) observer_->OnPerception(cloud, ego, perception_);
  out.record.counts = result.occupancy.counts;
  const double latency =
      params_.perception_latency >= 0.0 ? params_.perception_latency : out.record.compute_time;
  out.record.delivered = cloud.stamp + latency;
  pending_.Push(out.record.delivered, out);
}

void Agent::Plan(const PerceptionOutput& output) {
  ScanRecord record = output.record;
  LaneSelectorInput input;
  input.counts = record.counts;
  input.previous_counts = scans_.empty() ? record.counts : scans_.back().counts;
  input.time = record.stamp;
  const double d = track_->ToFrenet({odometry_.x, odometry_.y}).d;
  input.nearest_lane = NearestLane(lanes_->layout, d);
  const EgoLane before = selector_state_.lane;
  const LaneDecision decision = SelectLane(selector_state_, input, params_.selector);
  selector_state_ = decision.state;
  if (selector_state_.lane != before) path_hints_[Index(selector_state_.lane)] = -1;

  // The car ahead: in the lane being followed, or in the lane the ego is still in while it changes
  // lanes (the nearer of the two).
  const EgoLane target =
      selector_state_.lane == EgoLane::kOptimized ? input.nearest_lane : selector_state_.lane;
  EgoLane follow = target;
  double gap = output.nearest_ahead[Index(target)];
  if (output.nearest_ahead[Index(input.nearest_lane)] < gap) {
    follow = input.nearest_lane;
    gap = output.nearest_ahead[Index(follow)];
  }
  const double v_ego = std::max(0.0, odometry_.linear_x);
  if (std::isfinite(gap)) {
    const double dt = record.stamp - lead_stamp_;
    if (lead_.present && lead_lane_ == follow && dt > 0.0 && std::abs(gap - lead_.gap) < 15.0) {
      const double measured = v_ego + (gap - lead_.gap) / dt;
      lead_.speed = std::max(0.0, 0.5 * lead_.speed + 0.5 * measured);
    } else {
      lead_.speed = v_ego;
    }
    lead_.present = true;
    lead_.gap = gap;
  } else {
    lead_.present = false;
  }
  lead_stamp_ = record.stamp;
  lead_lane_ = follow;
  record.selected = selector_state_.lane;
  record.effective = decision.effective;
  record.reason = decision.reason;
  record.lead_present = lead_.present;
  record.lead_gap = lead_.gap;
  record.lead_speed = lead_.speed;
  scans_.push_back(record);
  if (observer_ != nullptr) observer_->OnPlan(record);
}

msgs::ControlCommand Agent::OnOdometry(const msgs::Odometry& odometry) {
  odometry_ = odometry;
  have_odometry_ = true;
  PerceptionOutput due;
  while (pending_.PopDue(odometry.stamp, due)) Plan(due);
  if (odometry.stamp + 1e-9 < next_control_) return command_;
  next_control_ = std::max(next_control_ + 1.0 / params_.control_rate, odometry.stamp);

  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t lane = Index(selector_state_.lane);
  const double v_ego = std::max(0.0, odometry.linear_x);
  LeadVehicle lead = lead_;
  if (lead.present) {
    // Where the lead is now, at its estimated speed since the scan.
    lead.gap -= (v_ego - lead.speed) * std::max(0.0, odometry.stamp - lead_stamp_);
  }
  const msgs::Trajectory trajectory =
      PublishTrajectory(lanes_->paths[lane], {odometry.x, odometry.y}, v_ego, lead,
                        params_.publisher, path_hints_[lane]);
  ControlRecord record;
  record.stamp = odometry.stamp;
  const double last_steering = command_.steering_angle;
  if (params_.controller == ControllerKind::kMpc) {
    const MpcResult r = mpc_.Control(odometry, trajectory, last_steering);
    record.qp_iterations = r.qp_iterations;
    record.qp_converged = r.status == MpcStatus::kOk;
    if (r.status != MpcStatus::kBadReference) {
      command_ = r.command;
    } else {
      command_.acceleration = params_.mpc.min_acceleration;
    }
  } else {
    command_ = PurePursuit(odometry, trajectory, params_.pure_pursuit, pure_pursuit_state_);
  }
  command_.stamp = odometry.stamp;
  record.compute_time = Since(t0);
  controls_.push_back(record);
  if (observer_ != nullptr) observer_->OnControl(odometry, trajectory, command_, record);
  return command_;
}

}  // namespace slipstream
