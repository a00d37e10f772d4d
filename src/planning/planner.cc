#include "planning/planner.h"

#include <algorithm>
#include <cmath>

namespace slipstream {
namespace {

std::size_t Index(EgoLane lane) { return static_cast<std::size_t>(lane); }

constexpr double kMinClosingSpeed = 1.0;  // m/s: LeadGap's floor on the closing speed

}  // namespace

std::string Validate(const PlannerParams& p) {
  if (std::string e = Validate(p.selector); !e.empty()) return "selector." + e;
  if (std::string e = Validate(p.nudge); !e.empty()) return "nudge." + e;
  if (std::string e = Validate(p.publisher); !e.empty()) return "publisher." + e;
  if (std::string e = Validate(p.predictive); !e.empty()) return "predictive." + e;
  return {};
}

Planner::Planner(const Track& track, const RaceLines& lines, const PlannerParams& params)
    : track_(&track), lines_(&lines), params_(params) {
  selector_state_.lane = EgoLane::kOuter;
}

ScanRecord Planner::Plan(const PerceivedScan& scan, const msgs::Odometry& odometry) {
  ScanRecord record;
  record.stamp = scan.stamp;
  record.delivered = scan.delivered;
  record.compute_time = scan.compute_time;
  record.counts = scan.counts;
  LaneSelectorInput input;
  input.counts = scan.counts;
  input.previous_counts = have_counts_ ? previous_counts_ : scan.counts;
  previous_counts_ = scan.counts;
  have_counts_ = true;
  input.time = scan.stamp;
  input.lateral_accel = odometry.linear_x * odometry.angular_z;
  const double d = track_->ToFrenet({odometry.x, odometry.y}).d;
  input.nearest_lane = ToEgoLane(NearestLane(lines_->layout, d));
  const EgoLane before = selector_state_.lane;
  std::array<NudgeResult, 4> against{};
  const bool nudge_on = params_.nudge.enabled;
  if (nudge_on) {
    // The car now: the odometry is current, only the points are as old as the perception
    // latency (0.7 s is 30 m and a lane change).
    ego_now_ = track_->ToFrenet({odometry.x, odometry.y}, scan.ego_s);
    // Each line against this scan's cars: the selected one may be passed by a shift, a target
    // with no room is none. The selected line last, so that its points stay in relative_.
    for (std::size_t k = 1; k <= 4; ++k) {
      const std::size_t line = (Index(before) + k) % 4;
      against[line] = NudgeAgainst(line, scan, line == Index(before) ? nudge_target_ : 0.0);
      input.no_room[line] = against[line].status == NudgeStatus::kNoRoom;
      input.previous_no_room[line] = previous_no_room_[line];
      previous_no_room_[line] = input.no_room[line];
    }
    input.passable = against[Index(before)].status == NudgeStatus::kShifted;
    input.held_up = HeldUp(scan, before, odometry);
  }
  const LaneDecision decision = SelectLane(selector_state_, input, params_.selector);
  selector_state_ = decision.state;
  const bool switched = selector_state_.lane != before;
  if (switched) {
    path_hints_[Index(selector_state_.lane)] = -1;
    // The shift was against the old line.
    nudge_target_ = nudge_at_ego_ = 0.0;
  }

  // The car ahead: in the lane being followed, or in the lane the ego is still in while it
  // changes lanes (the nearer of the two). With the nudge: in the shifted path's corridor or the
  // ego's.
  const EgoLane target =
      selector_state_.lane == EgoLane::kOptimized ? input.nearest_lane : selector_state_.lane;
  EgoLane follow = target;
  double gap = INFINITY;
  if (nudge_on) {
    // A new line starts from no shift (nudge_target_ was reset), as the loop above assumed.
    const NudgeResult nudge =
        switched ? NudgeAgainst(Index(selector_state_.lane), scan, 0.0) : against[Index(before)];
    nudge_target_ = nudge.offset;
    if (switched && params_.nudge.lane_change_rate > 0.0) {
      // The new line's path starts where the car is and ramps over to the line at the lane-change
      // rate, instead of a step of a lane's width that the MPC closes at its limits.
      nudge_at_ego_ = ego_lateral_;
      changing_lanes_ = true;
    }
    record.nudge = nudge.status;
    follow = selector_state_.lane;
    gap = LeadGap(scan, odometry);
  } else {
    gap = scan.nearest_ahead[Index(target)];
    if (scan.nearest_ahead[Index(input.nearest_lane)] < gap) {
      follow = input.nearest_lane;
      gap = scan.nearest_ahead[Index(follow)];
    }
  }
  UpdateLead(gap, follow, scan.stamp, std::max(0.0, odometry.linear_x));
  record.selected = selector_state_.lane;
  record.effective = decision.effective;
  record.reason = decision.reason;
  record.lead_present = lead_.present;
  record.lead_gap = lead_.gap;
  record.lead_speed = lead_.speed;
  record.nudge_offset = nudge_target_;
  return record;
}

void Planner::UpdateLead(double gap, EgoLane follow, double stamp, double ego_speed) {
  if (std::isfinite(gap)) {
    const double dt = stamp - lead_stamp_;
    if (lead_.present && lead_lane_ == follow && dt > 0.0 && std::abs(gap - lead_.gap) < 15.0) {
      const double measured = ego_speed + (gap - lead_.gap) / dt;
      lead_.speed = std::max(0.0, 0.5 * lead_.speed + 0.5 * measured);
    } else {
      lead_.speed = ego_speed;
    }
    lead_.present = true;
    lead_.gap = gap;
  } else {
    lead_.present = false;
  }
  lead_stamp_ = stamp;
  lead_lane_ = follow;
}

NudgeResult Planner::NudgeAgainst(std::size_t line, const PerceivedScan& scan, double previous) {
  const LanePath& path = lines_->paths[line];
  const LateralNudgeParams& p = params_.nudge;
  const double track_length = track_->Length();
  const auto ahead_of = [&](double s) { return std::remainder(s - scan.ego_s, track_length); };
  // The line's offset from the centerline over the window, by distance ahead along the track,
  // and the room to the track limits over it.
  const auto n = static_cast<long>(path.points.size());
  const auto at =
      static_cast<long>(NearestPathIndex(path, {scan.ego.x, scan.ego.y}, nudge_hints_[line]));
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
  for (const ObstaclePoint& o : scan.obstacles) {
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

PathShift Planner::PublishedShift() const {
  const LateralNudgeParams& p = params_.nudge;
  return {nudge_at_ego_, nudge_target_, changing_lanes_ ? p.lane_change_rate : p.lateral_rate};
}

bool Planner::HeldUp(const PerceivedScan& scan, EgoLane line,
                     const msgs::Odometry& odometry) const {
  // The car the gap keeping follows on this line (relative_ is against it), at the speed estimated
  // over the scans before: held up when the speed limit it sets is under the line's profile.
  if (!lead_.present || lead_lane_ != line) return false;
  const double gap = LeadGap(scan, odometry);
  if (!std::isfinite(gap)) return false;
  const double limit = GapSpeedLimit({true, gap, lead_.speed}, params_.publisher);
  const LanePath& path = lines_->paths[Index(line)];
  const auto at = static_cast<std::size_t>(std::max(0L, nudge_hints_[Index(line)]));
  return limit < path.points[at].speed - params_.nudge.held_up_margin;
}

double Planner::LeadGap(const PerceivedScan& scan, const msgs::Odometry& odometry) const {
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
  const double v_ego = std::max(0.0, odometry.linear_x);
  const double closing = lead_.present ? std::clamp(v_ego - lead_.speed, kMinClosingSpeed,
                                                    std::max(v_ego, kMinClosingSpeed))
                                       : v_ego;
  const double stretch = v_ego > closing ? v_ego / closing : 1.0;
  double gap = INFINITY;
  int in_corridor = 0;
  for (std::size_t k = 0; k < relative_.size(); ++k) {
    const double x = scan.obstacles[k].x_base;
    const double a = relative_[k].ahead;
    if (x <= 0.0 || a > p.range_ahead) continue;
    const double lateral = relative_[k].lateral;
    const double shifted =
        ShiftAt(published, stretch * std::max(a - ego_ahead_, 0.0), odometry.linear_x);
    if (std::abs(lateral - shifted) < p.lead_half_width ||
        (off_path && std::abs(lateral - ego_lateral_) < p.lead_half_width)) {
      ++in_corridor;
      gap = std::min(gap, x);
    }
  }
  return in_corridor >= p.min_points ? gap : INFINITY;
}

msgs::Trajectory Planner::Trajectory(const msgs::Odometry& odometry) {
  const std::size_t lane = Index(selector_state_.lane);
  const double v_ego = std::max(0.0, odometry.linear_x);
  LeadVehicle lead = lead_;
  if (lead.present) {
    // Where the lead is now, at its estimated speed since the scan.
    lead.gap -= (v_ego - lead.speed) * std::max(0.0, odometry.stamp - lead_stamp_);
  }
  // The shift at the ego follows the target at the rate the published ramp has.
  if (changing_lanes_ && std::abs(nudge_target_ - nudge_at_ego_) < 0.05) changing_lanes_ = false;
  const double step =
      PublishedShift().lateral_rate * std::max(0.0, odometry.stamp - last_control_stamp_);
  last_control_stamp_ = odometry.stamp;
  nudge_at_ego_ += std::clamp(nudge_target_ - nudge_at_ego_, -step, step);
  return PublishTrajectory(lines_->paths[lane], {odometry.x, odometry.y}, v_ego, lead,
                           params_.publisher, path_hints_[lane], PublishedShift());
}

}  // namespace slipstream
