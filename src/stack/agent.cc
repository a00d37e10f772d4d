#include "stack/agent.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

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
  if (std::string e = Validate(p.nudge); !e.empty()) return "nudge." + e;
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
      frenet_(track.frame()),
      mpc_(params.mpc) {
  selector_state_.lane = EgoLane::kOuter;
}

void Agent::OnPointCloud(const msgs::PointCloud& cloud) {
  if (!have_odometry_) return;
  const auto t0 = std::chrono::steady_clock::now();
  const Pose2 ego{odometry_.x, odometry_.y, odometry_.yaw};
  const PerceptionResult result = perception_.Process(cloud, ego, CropLane(selector_state_.lane));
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
  if (params_.nudge.enabled) {
    // Onto the track now, from the pose the scan was taken at (the ego moves on during the
    // latency; the track does not).
    const FrenetPoint ego_track = track_->ToFrenet({ego.x, ego.y});
    out.ego_x = ego.x;
    out.ego_y = ego.y;
    out.ego_s = ego_track.s;
    const double c = std::cos(ego.yaw), sn = std::sin(ego.yaw);
    out.obstacles.reserve(cropped.size());
    const LateralNudgeParams& nudge = params_.nudge;
    for (const std::uint32_t i : cropped) {
      const Vec3& p = points[i];
      // Far outside the window the nudge and the gap keeping look at (a few metres of slack for
      // the difference between the heading and the track).
      if (p.x < -nudge.range_behind - 5.0 || p.x > nudge.range_ahead + 5.0) continue;
      const Vec2 p_map{ego.x + c * p.x - sn * p.y, ego.y + sn * p.x + c * p.y};
      const std::optional<FrenetPoint> q = frenet_.Project(p_map, ego_track.s + p.x);
      // Off the track, or at its limits, is the wall, not a car (the NPCs stay on the track).
      if (!q || q->d > track_->WidthLeft(q->s) - nudge.edge_band ||
          q->d < nudge.edge_band - track_->WidthRight(q->s)) {
        continue;
      }
      out.obstacles.push_back({p.x, *q});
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
  input.nearest_lane = ToEgoLane(NearestLane(lanes_->layout, d));
  const EgoLane before = selector_state_.lane;
  std::array<NudgeResult, 4> against{};
  if (params_.nudge.enabled) {
    // The car now: the odometry is current, only the points are as old as the perception
    // latency (0.7 s is 30 m and a lane change).
    ego_now_ = track_->ToFrenet({odometry_.x, odometry_.y}, output.ego_s);
    // Each line against this scan's cars: the selected one may be passed by a shift, a target
    // with no room is none. The selected line last, so that its points stay in relative_.
    for (std::size_t k = 1; k <= 4; ++k) {
      const std::size_t line = (Index(before) + k) % 4;
      against[line] = NudgeAgainst(line, output, line == Index(before) ? nudge_target_ : 0.0);
      input.no_room[line] = against[line].status == NudgeStatus::kNoRoom;
      input.previous_no_room[line] = previous_no_room_[line];
      previous_no_room_[line] = input.no_room[line];
    }
    input.passable = against[Index(before)].status == NudgeStatus::kShifted;
    input.held_up = HeldUp(output, before);
  }
  const LaneDecision decision = SelectLane(selector_state_, input, params_.selector);
  selector_state_ = decision.state;
  if (selector_state_.lane != before) {
    path_hints_[Index(selector_state_.lane)] = -1;
    // The shift was against the old line.
    nudge_target_ = nudge_at_ego_ = 0.0;
  }

  // The car ahead: in the lane being followed, or in the lane the ego is still in while it changes
  // lanes (the nearer of the two). With the nudge: in the shifted path's corridor or the ego's.
  const EgoLane target =
      selector_state_.lane == EgoLane::kOptimized ? input.nearest_lane : selector_state_.lane;
  EgoLane follow = target;
  double gap = INFINITY;
  if (params_.nudge.enabled) {
    // A new line starts from no shift (nudge_target_ was reset), as the loop above assumed.
    const NudgeResult nudge = selector_state_.lane == before
                                  ? against[Index(before)]
                                  : NudgeAgainst(Index(selector_state_.lane), output, 0.0);
    nudge_target_ = nudge.offset;
    if (selector_state_.lane != before && params_.nudge.lane_change_rate > 0.0) {
      // The new line's path starts where the car is and ramps over to the line at the lane-change
      // rate, instead of a step of a lane's width that the MPC closes at its limits.
      nudge_at_ego_ = ego_lateral_;
      changing_lanes_ = true;
    }
    record.nudge = nudge.status;
    follow = selector_state_.lane;
    gap = LeadGap(output);
  } else {
    gap = output.nearest_ahead[Index(target)];
    if (output.nearest_ahead[Index(input.nearest_lane)] < gap) {
      follow = input.nearest_lane;
      gap = output.nearest_ahead[Index(follow)];
    }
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
  record.nudge_offset = nudge_target_;
  scans_.push_back(record);
  if (observer_ != nullptr) observer_->OnPlan(record);
}

NudgeResult Agent::NudgeAgainst(std::size_t line, const PerceptionOutput& output, double previous) {
  const LanePath& path = lanes_->paths[line];
  const LateralNudgeParams& p = params_.nudge;
  const double track_length = track_->Length();
  const auto ahead_of = [&](double s) { return std::remainder(s - output.ego_s, track_length); };
  // The line's offset from the centerline over the window, by distance ahead along the track,
  // and the room to the track limits over it.
  const auto n = static_cast<long>(path.points.size());
  const auto at =
      static_cast<long>(NearestPathIndex(path, {output.ego_x, output.ego_y}, nudge_hints_[line]));
  nudge_hints_[line] = at;
  const long behind = static_cast<long>(std::ceil(p.range_behind / path.spacing)) + 2;
  const long ahead = static_cast<long>(std::ceil(p.range_ahead / path.spacing)) + 2;
  window_ahead_.clear();
  window_d_.clear();
  double room_left = INFINITY, room_right = -INFINITY;
  for (long k = -behind; k <= ahead; ++k) {
    const auto i = static_cast<std::size_t>(((at + k) % n + n) % n);
    const double a = ahead_of(path.track_s[i]);
    if (!window_ahead_.empty() && a <= window_ahead_.back()) continue;
    window_ahead_.push_back(a);
    window_d_.push_back(path.track_d[i]);
    const double s = path.track_s[i];
    room_left = std::min(room_left, track_->WidthLeft(s) - p.limit_margin - path.track_d[i]);
    room_right = std::max(room_right, p.limit_margin - track_->WidthRight(s) - path.track_d[i]);
  }
  const auto line_d = [&](double a) {
    const auto it = std::lower_bound(window_ahead_.begin(), window_ahead_.end(), a);
    if (it == window_ahead_.begin()) return window_d_.front();
    if (it == window_ahead_.end()) return window_d_.back();
    const auto j = static_cast<std::size_t>(it - window_ahead_.begin());
    const double u = (a - window_ahead_[j - 1]) / (window_ahead_[j] - window_ahead_[j - 1]);
    return window_d_[j - 1] + u * (window_d_[j] - window_d_[j - 1]);
  };
  relative_.clear();
  for (const ObstaclePoint& o : output.obstacles) {
    const double a = ahead_of(o.track.s);
    relative_.push_back({a, o.track.d - line_d(a)});
  }
  ego_ahead_ = ahead_of(ego_now_.s);
  ego_lateral_ = ego_now_.d - line_d(ego_ahead_);
  NudgeInput in;
  in.points = relative_;
  in.room_left = room_left;
  in.room_right = room_right;
  in.previous_offset = previous;
  if (line == Index(selector_state_.lane)) {
    // The controller's error beside the path it was given, while it follows that path (not while
    // it changes lanes), at most max_tracking_offset.
    const double error = ego_lateral_ - nudge_at_ego_;
    if (std::abs(error) < p.lead_half_width) {
      in.tracking_offset = std::clamp(error, -p.max_tracking_offset, p.max_tracking_offset);
    }
  }
  return ComputeNudge(in, p);
}

PathShift Agent::PublishedShift() const {
  const LateralNudgeParams& p = params_.nudge;
  return {nudge_at_ego_, nudge_target_, changing_lanes_ ? p.lane_change_rate : p.lateral_rate};
}

bool Agent::HeldUp(const PerceptionOutput& output, EgoLane line) const {
  // The car the gap keeping follows on this line (relative_ is against it), at the speed estimated
  // over the scans before: held up when the speed limit it sets is under the line's profile.
  if (!lead_.present || lead_lane_ != line) return false;
  const double gap = LeadGap(output);
  if (!std::isfinite(gap)) return false;
  const double limit = GapSpeedLimit({true, gap, lead_.speed}, params_.publisher);
  const LanePath& path = lanes_->paths[Index(line)];
  const auto at = static_cast<std::size_t>(std::max(0L, nudge_hints_[Index(line)]));
  return limit < path.points[at].speed - params_.nudge.held_up_margin;
}

namespace {
constexpr double kMinClosingSpeed = 1.0;  // m/s: LeadGap's floor on the closing speed
}  // namespace

double Agent::LeadGap(const PerceptionOutput& output) const {
  // The nearest point in front within the corridor of the path as published (the shift at the
  // ego ramping to the target), or of the ego's own line while it is more than the corridor
  // away from that path (changing lanes). relative_ and ego_lateral_ are against the selected
  // line (NudgeAgainst).
  const LateralNudgeParams& p = params_.nudge;
  const bool off_path = std::abs(ego_lateral_ - nudge_at_ego_) >= p.lead_half_width;
  const PathShift published = PublishedShift();
  // The path where the ego will reach a point: the points are a car that drives on, so the ego
  // gets there at the closing speed (to the lead's estimated speed; its own for a car not seen
  // before), and a ramping path has moved further by then than at the point's distance now.
  const double v_ego = std::max(0.0, odometry_.linear_x);
  const double closing = lead_.present ? std::clamp(v_ego - lead_.speed, kMinClosingSpeed,
                                                    std::max(v_ego, kMinClosingSpeed))
                                       : v_ego;
  const double stretch = v_ego > closing ? v_ego / closing : 1.0;
  double gap = INFINITY;
  int in_corridor = 0;
  for (std::size_t k = 0; k < relative_.size(); ++k) {
    const double x = output.obstacles[k].x_base;
    const double a = relative_[k].ahead;
    if (x <= 0.0 || a > p.range_ahead) continue;
    const double lateral = relative_[k].lateral;
    const double shifted =
        ShiftAt(published, stretch * std::max(a - ego_ahead_, 0.0), odometry_.linear_x);
    if (std::abs(lateral - shifted) < p.lead_half_width ||
        (off_path && std::abs(lateral - ego_lateral_) < p.lead_half_width)) {
      ++in_corridor;
      gap = std::min(gap, x);
    }
  }
  return in_corridor >= p.min_points ? gap : INFINITY;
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
  // The shift at the ego follows the target at the rate the published ramp has.
  if (changing_lanes_ && std::abs(nudge_target_ - nudge_at_ego_) < 0.05) changing_lanes_ = false;
  const PathShift shift_before = PublishedShift();
  const double step =
      shift_before.lateral_rate * std::max(0.0, odometry.stamp - last_control_stamp_);
  last_control_stamp_ = odometry.stamp;
  nudge_at_ego_ += std::clamp(nudge_target_ - nudge_at_ego_, -step, step);
  const PathShift shift = PublishedShift();
  const msgs::Trajectory trajectory =
      PublishTrajectory(lanes_->paths[lane], {odometry.x, odometry.y}, v_ego, lead,
                        params_.publisher, path_hints_[lane], shift);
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
