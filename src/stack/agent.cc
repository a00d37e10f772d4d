#include "stack/agent.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace slipstream {
namespace {

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string Validate(const StackParams& p) {
  if (std::string e = Validate(p.perception); !e.empty()) return "perception." + e;
  if (std::string e = Validate(p.planner); !e.empty()) return "planner." + e;
  if (std::string e = Validate(p.mpc); !e.empty()) return "mpc." + e;
  if (!std::isfinite(p.perception_latency) || p.perception_latency > 10.0) {
    return "perception_latency: must be <= 10 s (negative: measured)";
  }
  if (!(p.control_rate > 0.0 && p.control_rate <= 1000.0)) {
    return "control_rate: must be in (0, 1000] Hz";
  }
  return {};
}

Agent::Agent(const Track& track, const RaceLines& lines, const StackParams& params)
    : track_(&track),
      params_(params),
      perception_(track, lines.layout, params.perception),
      frenet_(track.frame()),
      planner_(track, lines, params.planner),
      mpc_(params.mpc) {}

void Agent::OnPointCloud(const msgs::PointCloud& cloud) {
  if (!have_odometry_) return;
  const auto t0 = std::chrono::steady_clock::now();
  const Pose2 ego{odometry_.x, odometry_.y, odometry_.yaw};
  const PerceptionResult result =
      perception_.Process(cloud, ego, CropLane(planner_.selected_line()));
  PerceivedScan scan;
  const LateralNudgeParams& nudge = params_.planner.nudge;
  DescribeScan(perception_, ego, *track_, frenet_, nudge.enabled ? &nudge : nullptr, scan);
  scan.stamp = cloud.stamp;
  scan.compute_time = Since(t0);
  if (observer_ != nullptr) observer_->OnPerception(cloud, ego, perception_);
  scan.counts = result.occupancy.counts;
  const double latency =
      params_.perception_latency >= 0.0 ? params_.perception_latency : scan.compute_time;
  scan.delivered = cloud.stamp + latency;
  pending_.Push(scan.delivered, std::move(scan));
}

msgs::ControlCommand Agent::OnOdometry(const msgs::Odometry& odometry) {
  odometry_ = odometry;
  have_odometry_ = true;
  PerceivedScan due;
  while (pending_.PopDue(odometry.stamp, due)) {
    scans_.push_back(planner_.Plan(due, odometry_));
    if (observer_ != nullptr) observer_->OnPlan(scans_.back());
  }
  if (odometry.stamp + 1e-9 < next_control_) return command_;
  next_control_ = std::max(next_control_ + 1.0 / params_.control_rate, odometry.stamp);

  const auto t0 = std::chrono::steady_clock::now();
  const msgs::Trajectory trajectory = planner_.Trajectory(odometry);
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
