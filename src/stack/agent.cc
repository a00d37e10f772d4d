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

Agent::Agent(const Track& track, const RaceLines& lines, const StackParams& params)
    : track_(&track),
      params_(params),
      perception_(track, lines.layout, params.perception),
      frenet_(track.frame()),
      planner_(track, lines, params.planner),
      mpc_(params.mpc) {
  if (params.planner.predictive.enabled) {
    predictive_.emplace(track, lines, params.planner.predictive, params.planner.publisher);
  }
}

void Agent::OnPointCloud(const msgs::PointCloud& cloud) {
  if (!have_odometry_) return;
  const DegradedModeParams& d = params_.degraded;
  const std::optional<Pose2> pose = PoseAt(cloud.stamp);
  // A scan behind one already processed would send the planner back in time; one older than the
  // history would be placed with a pose the car left long ago.
  if (!(cloud.stamp > last_scan_stamp_) || !pose ||
      odometry_.stamp - cloud.stamp > d.max_scan_age) {
    ++degraded_.late_scans_dropped;
    return;
  }
  last_scan_stamp_ = cloud.stamp;
  const auto t0 = std::chrono::steady_clock::now();
  const Pose2 ego = *pose;
  // The speed of the odometry the pose came from: seeds new tracks (lanes.method tracks).
  const PerceptionResult result =
      perception_.Process(cloud, ego, CropLane(selected_lane()), odometry_.linear_x);
  PerceivedScan scan;
  const LateralNudgeParams& nudge = params_.planner.nudge;
  DescribeScan(perception_, ego, *track_, frenet_, nudge.enabled && !predictive_ ? &nudge : nullptr,
               scan);
  scan.stamp = cloud.stamp;
  scan.compute_time = Since(t0);
  if (observer_ != nullptr) observer_->OnPerception(cloud, ego, perception_);
  scan.counts = result.occupancy.counts;
  // With tracks the gap keeping follows the tracked cars' rears, not the nearest point.
  if (params_.perception.lanes.method == LaneMethod::kTracks)
    scan.nearest_ahead = result.nearest_track_ahead;
  const double latency =
      params_.perception_latency >= 0.0 ? params_.perception_latency : scan.compute_time;
  if (predictive_) {
    // Each tracked car's path over the planning horizon from when the planner gets the scan.
    PredictionParams prediction = params_.perception.prediction;
    prediction.horizon =
        std::max(prediction.horizon, params_.planner.predictive.rollout.horizon + latency);
    for (const TrackedObject& t : perception_.tracked()) {
      scan.objects.push_back(PredictObject(t, *track_, params_.perception.tracker, prediction));
    }
    const double range = params_.planner.predictive.tentative_range;
    if (range > 0.0 && perception_.tracker() != nullptr) {
      for (const TrackedObject& t : perception_.tracker()->tracks()) {
        if (t.confirmed || !t.SeenInLastScan() ||
            std::hypot(t.box.center.x - ego.x, t.box.center.y - ego.y) > range)
          continue;
        scan.objects.push_back(PredictObject(t, *track_, params_.perception.tracker, prediction));
      }
    }
  }
  scan.delivered = cloud.stamp + latency;
  pending_.Push(scan.delivered, std::move(scan));
}

std::optional<Pose2> Agent::PoseAt(double stamp) const {
  // The latest pose at or before the stamp (the scan is taken from there; in the simulator it is
  // the last odometry, the scan arriving before the odometry of its own instant).
  for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
    if (it->stamp <= stamp) return Pose2{it->x, it->y, it->yaw};
  }
  return std::nullopt;
}

Agent::OdometryVerdict Agent::Judge(const msgs::Odometry& odometry,
                                    const msgs::Odometry& predicted) {
  if (!IsFinite(odometry)) return OdometryVerdict::kRejected;
  if (!have_odometry_) return OdometryVerdict::kRelocated;  // the first: nothing to compare with
  const DegradedModeParams& d = params_.degraded;
  const double gate = d.odometry_gate + d.odometry_gate_growth * (odometry.stamp - last_believed_);
  if (std::hypot(odometry.x - predicted.x, odometry.y - predicted.y) <= gate) {
    outliers_since_.reset();
    return OdometryVerdict::kBelieved;
  }
  if (!outliers_since_) outliers_since_ = odometry.stamp;
  if (odometry.stamp - *outliers_since_ < d.max_outlier_time) return OdometryVerdict::kRejected;
  // Outliers for this long are where the car is: start the controller cold there.
  outliers_since_.reset();
  mpc_.Reset();
  return OdometryVerdict::kRelocated;
}

msgs::ControlCommand Agent::OnOdometry(const msgs::Odometry& odometry) {
  // Where the car should be at this message's stamp: the gate's reference, the filter's prior and
  // what stands in for a rejected message.
  const msgs::Odometry predicted =
      have_odometry_ ? DeadReckon(odometry_, command_.acceleration, odometry.stamp) : odometry;
  const OdometryVerdict verdict = Judge(odometry, predicted);
  if (verdict == OdometryVerdict::kRejected) {
    ++degraded_.odometry_rejected;
    // Before any odometry was believed there is nothing to dead-reckon from, nor to drive by.
    if (!have_odometry_ || !std::isfinite(odometry.stamp)) return command_;
    odometry_ = predicted;
    return Step(odometry_.stamp, true);
  }
  odometry_ = odometry;
  const double gain = params_.degraded.odometry_filter_gain;
  if (verdict == OdometryVerdict::kBelieved && gain < 1.0) {
    odometry_.x = predicted.x + gain * (odometry.x - predicted.x);
    odometry_.y = predicted.y + gain * (odometry.y - predicted.y);
  }
  have_odometry_ = true;
  last_believed_ = odometry.stamp;
  return Step(odometry_.stamp, false);
}

msgs::ControlCommand Agent::OnClock(double stamp) {
  if (!have_odometry_ || !std::isfinite(stamp) ||
      stamp - last_believed_ <= params_.degraded.odometry_timeout || stamp <= odometry_.stamp) {
    return command_;
  }
  odometry_ = DeadReckon(odometry_, command_.acceleration, stamp);
  return Step(stamp, true);
}

msgs::ControlCommand Agent::Step(double stamp, bool dead_reckoned) {
  history_.push_back(odometry_);
  while (history_.front().stamp < stamp - 1.0) history_.pop_front();
  PerceivedScan due;
  while (pending_.PopDue(stamp, due)) {
    scans_.push_back(predictive_ ? predictive_->Plan(due, odometry_)
                                 : planner_.Plan(due, odometry_));
    last_plan_ = stamp;
    if (observer_ != nullptr) observer_->OnPlan(scans_.back());
  }
  if (stamp + 1e-9 < next_control_) return command_;
  next_control_ = std::max(next_control_ + 1.0 / params_.control_rate, stamp);

  const auto t0 = std::chrono::steady_clock::now();
  const msgs::Odometry& odometry = odometry_;
  trajectory_ = predictive_ ? predictive_->Trajectory(odometry) : planner_.Trajectory(odometry);
  const msgs::Trajectory& trajectory = trajectory_;
  ControlRecord record;
  record.stamp = stamp;
  const double last_steering = command_.steering_angle;
  msgs::ControlCommand command = command_;
  if (params_.controller == ControllerKind::kMpc) {
    const MpcResult r = mpc_.Control(odometry, trajectory, last_steering);
    record.qp_iterations = r.qp_iterations;
    record.qp_converged = r.status == MpcStatus::kOk;
    if (r.status != MpcStatus::kBadReference) {
      command = r.command;
    } else {
      command.acceleration = params_.mpc.min_acceleration;
    }
  } else {
    command = PurePursuit(odometry, trajectory, params_.pure_pursuit, pure_pursuit_state_);
  }
  if (controller_tap_) controller_tap_(command);
  const DegradedModeParams& d = params_.degraded;
  if (!std::isfinite(command.steering_angle) || !std::isfinite(command.acceleration)) {
    // One glitch: the last command again (20 ms old). Twice in a row, the controller's own state
    // (a NaN warm start) is what makes it: brake on the last steering and start it cold. Not cold
    // at once: that forgets the understeer estimate, and the car runs wide for a second (one NaN
    // in 20 steps cost 10.9 s of track limits on the training race when it did).
    ++degraded_.nonfinite_commands;
    command = command_;
    if (++nonfinite_in_row_ >= 2) {
      command.acceleration = d.nonfinite_brake;
      mpc_.Reset();
      pure_pursuit_state_ = {};
    }
  } else {
    nonfinite_in_row_ = 0;
  }
  if (dead_reckoned) {
    ++degraded_.dead_reckoned_steps;
    const bool long_blind = stamp - last_believed_ > d.dead_reckoning_brake_after;
    command.acceleration =
        std::min(command.acceleration, long_blind ? d.dead_reckoning_accel : 0.0);
  } else if (last_plan_ && stamp - *last_plan_ > d.perception_timeout) {
    ++degraded_.coasting_steps;
    command.acceleration = std::min(command.acceleration, 0.0);
  }
  command_ = command;
  command_.stamp = stamp;
  record.compute_time = Since(t0);
  controls_.push_back(record);
  if (observer_ != nullptr) observer_->OnControl(odometry, trajectory, command_, record);
  return command_;
}

}  // namespace slipstream
