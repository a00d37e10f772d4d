#include "planning/predictive_planner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "geometry/angles.h"

namespace slipstream {
namespace {

std::size_t Index(EgoLane line) { return static_cast<std::size_t>(line); }
std::uint8_t Bit(EgoLane line) { return static_cast<std::uint8_t>(1U << Index(line)); }

// The line among `lines` whose offset at the car's s is nearest the car's.
EgoLane NearestLine(const LineTable& table, const FrenetPoint& car,
                    std::initializer_list<EgoLane> lines) {
  EgoLane nearest = *lines.begin();
  double best = INFINITY;
  for (EgoLane line : lines) {
    const double gap = std::abs(LineOffsetAt(table, line, car.s).d - car.d);
    if (gap < best) best = gap, nearest = line;
  }
  return nearest;
}

constexpr double kTimelineRange = 400.0;  // m of track either side of the ego a car is planned on

}  // namespace

std::string Validate(const PredictiveParams& p) {
  if (std::string e = Validate(p.rollout); !e.empty()) return "rollout." + e;
  if (!(p.lateral_accel > 0.0 && p.lateral_accel <= 20.0)) {
    return "lateral_accel: must be in (0, 20] m/s^2";
  }
  if (!(p.min_transition > 0.0 && p.min_transition <= 2000.0)) {
    return "min_transition: must be in (0, 2000] m";
  }
  if (!(p.long_transition_ratio >= 1.0 && p.long_transition_ratio <= 10.0)) {
    return "long_transition_ratio: must be in [1, 10]";
  }
  if (!(p.line_offset >= 0.0 && p.line_offset <= 20.0)) return "line_offset: must be in [0, 20] m";
  if (!(p.offset_cost >= 0.0 && p.offset_cost <= 10.0))
    return "offset_cost: must be in [0, 10] s/m";
  if (!(p.terminal_distance >= 0.0 && p.terminal_distance <= 1e5)) {
    return "terminal_distance: must be in [0, 100000] m";
  }
  if (!(p.risk_weight >= 0.0 && p.risk_weight <= 100.0))
    return "risk_weight: must be in [0, 100] s";
  if (!(p.risk_scale > 0.0 && p.risk_scale <= 100.0)) return "risk_scale: must be in (0, 100] m";
  if (!(p.switch_penalty >= 0.0 && p.switch_penalty <= 100.0)) {
    return "switch_penalty: must be in [0, 100] s";
  }
  if (!(p.min_commit_time >= 0.0 && p.min_commit_time <= 60.0)) {
    return "min_commit_time: must be in [0, 60] s";
  }
  if (!(p.replan_error > 0.0 && p.replan_error <= 50.0))
    return "replan_error: must be in (0, 50] m";
  if (!(p.tentative_range >= 0.0 && p.tentative_range <= 1000.0))
    return "tentative_range: must be in [0, 1000] m";
  return {};
}

std::size_t LatestFailing(std::span<const PlanCandidate> candidates) {
  std::size_t latest = 0;
  for (std::size_t k = 1; k < candidates.size(); ++k) {
    if (candidates[k].rollout.violation_time > candidates[latest].rollout.violation_time + 1e-9) {
      latest = k;
    }
  }
  return latest;
}

std::string CandidateName(const PlanCandidate& c, LaneDecisionReason reason) {
  if (reason == LaneDecisionReason::kBlocked) {
    return c.keep ? "follow" : "follow " + CandidateName(c, LaneDecisionReason::kSwitch);
  }
  if (c.keep) return "keep";
  if (c.plan.offset == 0.0)
    return fmt::format("{} {:.0f} m", ToString(c.plan.target), c.plan.length);
  return fmt::format("{}{:+g} {:.0f} m", ToString(c.plan.target), c.plan.offset, c.plan.length);
}

PredictivePlanner::PredictivePlanner(const Track& track, const RaceLines& lines,
                                     const PredictiveParams& params,
                                     const TrajectoryPublisherParams& publisher)
    : track_(&track),
      table_(BuildLineTable(track, lines)),
      params_(params),
      publisher_(publisher) {}

void PredictivePlanner::BuildTimelines(std::span<const PredictedObject> objects, double stamp,
                                       double ego_s) {
  const RolloutParams& r = params_.rollout;
  const auto steps = static_cast<std::size_t>(std::floor(r.horizon / r.step + 1e-9)) + 1;
  const double L = table_.length;
  timelines_stamp_ = stamp;
  std::size_t used = 0;
  for (const PredictedObject& o : objects) {
    if (std::abs(PeriodicDifference(o.s, ego_s, L)) > kTimelineRange) continue;
    if (timelines_.size() <= used) timelines_.emplace_back();
    ObjectTimeline& t = timelines_[used++];
    t.id = o.id;
    t.length = o.box.length > 0.0 ? o.box.length : t.length;
    t.width = o.box.width > 0.0 ? o.box.width : t.width;
    for (std::vector<double>* v : {&t.s, &t.d, &t.v_s, &t.sigma_s, &t.sigma_d}) v->resize(steps);
    // The path from "now" (o.time), interpolated at the rollout's steps from `stamp`; past its
    // end at its last offset and speed.
    double t0 = o.time, s0 = o.s, d0 = o.d, v0 = o.v_s, ss0 = o.sigma_s, sd0 = o.sigma_d;
    std::size_t next = 0;
    for (std::size_t i = 0; i < steps; ++i) {
      const double time = stamp + static_cast<double>(i) * r.step;
      while (next < o.path.size() && o.path[next].time <= time) {
        const PredictedState& p = o.path[next++];
        t0 = p.time;
        s0 = p.s;
        d0 = p.d;
        v0 = p.v_s;
        ss0 = p.sigma_s;
        sd0 = p.sigma_d;
      }
      double s = s0 + v0 * (time - t0), d = d0, v = v0, ss = ss0, sd = sd0;
      if (next < o.path.size()) {
        const PredictedState& p = o.path[next];
        const double u = (time - t0) / std::max(p.time - t0, 1e-9);
        s = s0 + u * PeriodicDifference(p.s, s0, L);
        d = d0 + u * (p.d - d0);
        v = v0 + u * (p.v_s - v0);
        ss = ss0 + u * (p.sigma_s - ss0);
        sd = sd0 + u * (p.sigma_d - sd0);
      }
      t.s[i] = WrapPeriodic(s, L);
      t.d[i] = d;
      t.v_s[i] = v;
      t.sigma_s[i] = ss;
      t.sigma_d[i] = sd;
    }
  }
  timelines_.resize(used);
}

const PredictiveDecision& PredictivePlanner::Decide(std::span<const PredictedObject> objects,
                                                    const msgs::Odometry& odometry) {
  const FrenetPoint ego = s_hint_ < 0.0 ? track_->ToFrenet({odometry.x, odometry.y})
                                        : track_->ToFrenet({odometry.x, odometry.y}, s_hint_);
  s_hint_ = ego.s;
  ego_ = ego;
  const double v = std::max(0.0, odometry.linear_x);
  // The car is planned from the plan it follows (its offset, slope and curvature there), so that
  // a new plan continues the old one. When it is off its plan by more than replan_error (braking
  // in a turn, it can lag a transition by metres, and a plan from the old one's state would then
  // ask it for a step), from where it is with the old plan's slope: not the way it is heading,
  // since a car that overshot its plan sideways is heading away from it, and a quintic from that
  // slope overshoots further (seed 84 at 0.7 s: from a slope of −0.24, 0.7 m past the outer
  // limit; docs/experiments/predictive.md step 11). On the first cycle, from where it is and
  // where it is heading (its velocity's direction against the track's).
  LateralSample from;
  bool replan = !have_plan_;
  if (have_plan_) {
    const LateralSample on_plan = PlanOffsetAt(plan_, table_, ego.s);
    replan = std::abs(ego.d - on_plan.d) > params_.replan_error;
    from = replan ? LateralSample{ego.d, on_plan.d1, 0.0} : on_plan;
  } else {
    const double course =
        odometry.yaw + std::atan2(odometry.linear_y, std::max(odometry.linear_x, 1.0));
    from = {ego.d, std::tan(std::clamp(WrapAngle(course - table_.HeadingAt(ego.s)), -1.0, 1.0)),
            0.0};
  }
  if (replan) {
    // To the line nearest the car, as the shortest transition.
    const EgoLane nearest = NearestLine(
        table_, ego, {EgoLane::kOuter, EgoLane::kCenter, EgoLane::kInner, EgoLane::kOptimized});
    const double shift = LineOffsetAt(table_, nearest, ego.s).d - ego.d;
    const double length =
        std::max(params_.min_transition, MinTransitionLength(shift, v, params_.lateral_accel));
    plan_ = MakeTransition(table_, ego.s, from, nearest, length, Bit(nearest));
    have_plan_ = true;
  }
  BuildTimelines(objects, odometry.stamp, ego.s);
  objects_.assign(objects.begin(), objects.end());  // for the gap keeping until the next scan

  // The candidates: the plan followed, then each line, and each line shifted line_offset to
  // either side, over a short and a long transition.
  PredictiveDecision& out = decision_;
  out.candidates.clear();
  out.candidates.push_back({plan_, true, {}, INFINITY});
  const bool moving = InTransition(plan_, table_, ego.s);
  const std::uint8_t from_lines = moving ? plan_.speed_lines : Bit(plan_.target);
  const double o = params_.line_offset;
  for (EgoLane line : {EgoLane::kOuter, EgoLane::kCenter, EgoLane::kInner, EgoLane::kOptimized}) {
    for (double offset : {0.0, -o, o}) {
      if (offset != 0.0 && o == 0.0) break;
      const double shift = LineOffsetAt(table_, line, ego.s).d + offset - from.d;
      if (line == plan_.target && offset == plan_.offset && (!moving || std::abs(shift) < 0.05)) {
        continue;
      }
      const double short_length =
          std::max(params_.min_transition, MinTransitionLength(shift, v, params_.lateral_accel));
      for (double length : {short_length, short_length * params_.long_transition_ratio}) {
        out.candidates.push_back(
            {MakeTransition(table_, ego.s, from, line, length, from_lines, offset),
             false,
             {},
             INFINITY});
      }
    }
  }

  // Each driven over the horizon against the predicted cars; then the cost of those that pass.
  const RolloutStart start{ego.s, v, ego.d - from.d};
  double best_progress = -INFINITY;
  out.feasible = 0;
  for (PlanCandidate& c : out.candidates) {
    c.rollout = Rollout(c.plan, table_, start, timelines_, params_.rollout, publisher_, scratch_);
    if (c.rollout.feasible()) {
      ++out.feasible;
      best_progress = std::max(best_progress, c.rollout.progress);
    }
  }
  const double fastest_lap = *std::min_element(table_.lap_time.begin(), table_.lap_time.end());
  const double v_ref = std::max(v, 10.0);
  out.chosen = 0;
  double best_cost = INFINITY;
  for (std::size_t k = 0; k < out.candidates.size(); ++k) {
    PlanCandidate& c = out.candidates[k];
    if (!c.rollout.feasible()) continue;
    const double line_cost = (table_.lap_time[Index(c.plan.target)] - fastest_lap) / table_.length *
                                 params_.terminal_distance +
                             params_.offset_cost * std::abs(c.plan.offset);
    // Held under the line's speed at the horizon (behind a car), it loses more time getting back
    // to it: (Δv)² / (2 a v) against a car already at that speed.
    const double v_line = PlanSpeedAt(c.plan, table_, ego.s + c.rollout.progress);
    const double deficit = std::max(0.0, v_line - c.rollout.end_speed);
    const double regain =
        deficit * deficit / (2.0 * params_.rollout.max_accel * std::max(v_line, 1.0));
    const double clearance = std::max(0.0, c.rollout.min_clearance);
    c.cost = (best_progress - c.rollout.progress) / v_ref + regain + line_cost +
             params_.risk_weight * std::exp(-clearance / params_.risk_scale) +
             (c.keep ? 0.0 : params_.switch_penalty);
    if (c.cost < best_cost) {
      best_cost = c.cost;
      out.chosen = k;
    }
  }
  // None passes: the fallback is the candidate that fails latest (the plan followed on a tie),
  // behind whatever is ahead (the rollout's gap keeping is the published trajectory's) — the
  // most time to react, and a way out where the plan followed has none (it overshoots the track
  // limits, or a car moves across it). A plan chosen less than min_commit_time ago is kept while
  // it passes.
  if (out.feasible == 0) out.chosen = LatestFailing(out.candidates);
  const bool committed = odometry.stamp - plan_since_ < params_.min_commit_time &&
                         out.candidates[0].rollout.feasible();
  if (committed && out.chosen != 0) {
    out.chosen = 0;
    out.reason = LaneDecisionReason::kPaused;
  } else {
    out.reason = out.feasible == 0                 ? LaneDecisionReason::kBlocked
                 : out.candidates[out.chosen].keep ? LaneDecisionReason::kKeep
                                                   : LaneDecisionReason::kSwitch;
  }
  if (!out.candidates[out.chosen].keep) plan_since_ = odometry.stamp;
  plan_ = out.candidates[out.chosen].plan;
  return out;
}

ScanRecord PredictivePlanner::Plan(const PerceivedScan& scan, const msgs::Odometry& odometry) {
  const PredictiveDecision& decision = Decide(scan.objects, odometry);
  const PlanCandidate& chosen = decision.candidates[decision.chosen];
  ScanRecord record;
  record.stamp = scan.stamp;
  record.delivered = scan.delivered;
  record.compute_time = scan.compute_time;
  record.counts = scan.counts;
  record.selected = plan_.target;
  // The lane the car is nearest, as the paper's rules would have judged.
  record.effective =
      NearestLine(table_, ego_, {EgoLane::kOuter, EgoLane::kCenter, EgoLane::kInner});
  record.reason = decision.reason;
  record.lead_present = chosen.rollout.lead_present;
  record.lead_gap = chosen.rollout.lead_gap;
  record.lead_speed = chosen.rollout.lead_speed;
  record.candidate = CandidateName(chosen, decision.reason);
  record.feasible = decision.feasible;
  record.candidates = static_cast<int>(decision.candidates.size());
  return record;
}

LeadVehicle PredictivePlanner::LeadAt(double stamp, double ego_s, double ego_speed) const {
  // The nearest predicted car ahead in the plan's corridor, moved on at its speed since its time.
  const RolloutParams& r = params_.rollout;
  LeadVehicle lead;
  double best = INFINITY;
  for (const PredictedObject& o : objects_) {
    const double dt = std::max(0.0, stamp - o.time);
    const double s = WrapPeriodic(o.s + o.v_s * dt, table_.length);
    const double d = o.lane_change ? o.d + o.v_d * dt : o.d;
    const double ds = PeriodicDifference(s, ego_s, table_.length);
    const double length = o.box.length > 0.0 ? o.box.length : r.ego_length;
    const double width = o.box.width > 0.0 ? o.box.width : r.ego_width;
    if (ds <= 0.0 || ds > 250.0) continue;
    const double v_o = o.v_s * (1.0 - table_.At(table_.curvature, s) * d);
    const double catch_gap =
        LongitudinalNeed(r, 0.5 * (r.ego_length + length), o.sigma_s, ego_speed - v_o);
    bool in = InCorridor(plan_, table_, s, d, v_o, ds, ego_speed,
                         0.5 * (r.ego_width + width) + r.follow_margin, catch_gap, r.horizon);
    // A tentative car (id 0: tentative_range) has no timeline of its own to find; it is
    // followed once in the corridor.
    if (!in && o.lane_change && r.follow_moving_in && o.id != 0) {
      // Moving into the corridor while still ahead (the rollout's rule), from its timeline.
      const auto t = std::find_if(timelines_.begin(), timelines_.end(),
                                  [&](const ObjectTimeline& x) { return x.id == o.id; });
      const auto k0 = static_cast<std::size_t>(
          std::max(0.0, std::floor((stamp - timelines_stamp_) / r.step + 1e-9)));
      if (t != timelines_.end() && k0 + 1 < t->s.size()) {
        const int entry = FirstIntoCorridor(plan_, table_, std::span(t->s).subspan(k0),
                                            std::span(t->d).subspan(k0),
                                            0.5 * (r.ego_width + width) + r.follow_margin);
        in = entry > 0 && AheadWhenItMovesIn(entry, t->s[k0 + static_cast<std::size_t>(entry)],
                                             ego_s, ego_speed, r.step, table_.length);
      }
    }
    if (!in) continue;
    const double gap = ds - 0.5 * length;
    if (gap < best) {
      best = gap;
      lead.present = true;
      lead.gap = gap;
      lead.speed = v_o;
    }
  }
  return lead;
}

msgs::Trajectory PredictivePlanner::Trajectory(const msgs::Odometry& odometry) {
  msgs::Trajectory out;
  out.stamp = odometry.stamp;
  out.spacing = 1.0;
  const FrenetPoint ego = s_hint_ < 0.0 ? track_->ToFrenet({odometry.x, odometry.y})
                                        : track_->ToFrenet({odometry.x, odometry.y}, s_hint_);
  s_hint_ = ego.s;
  if (!have_plan_) {
    // Before the first scan: the line nearest the car from where it is.
    Decide({}, odometry);
  }
  const auto n = static_cast<std::size_t>(publisher_.points);
  out.points.resize(n);
  // Points 1 m apart along the plan: a centreline step of 1 / |dp/ds| (dp/ds = ((1 − κd), d')).
  double s = ego.s;
  for (std::size_t k = 0; k < n; ++k) {
    const LateralSample p = PlanOffsetAt(plan_, table_, s);
    const double heading = table_.HeadingAt(s);
    const double along = 1.0 - table_.At(table_.curvature, s) * p.d;
    msgs::TrajectoryPoint& q = out.points[k];
    const Vec2 xy = table_.CenterAt(s) + p.d * LeftNormal(UnitFromAngle(heading));
    q.x = xy.x;
    q.y = xy.y;
    q.yaw = WrapAngle(heading + std::atan2(p.d1, along));
    q.speed = PlanSpeedAt(plan_, table_, s);
    q.banking = table_.At(table_.banking, s);
    s += 1.0 / std::max(std::hypot(along, p.d1), 0.1);
  }
  // Curvature from the headings (central differences), braking ahead of each drop in speed, and
  // the acceleration between points.
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, n - 1);
    out.points[k].curvature =
        b > a ? WrapAngle(out.points[b].yaw - out.points[a].yaw) / static_cast<double>(b - a) : 0.0;
  }
  for (std::size_t k = n - 1; k-- > 0;) {
    const double next = out.points[k + 1].speed;
    out.points[k].speed =
        std::min(out.points[k].speed, std::sqrt(next * next + 2.0 * publisher_.max_decel));
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double v0 = out.points[k].speed, v1 = out.points[k + 1].speed;
    out.points[k].acceleration = 0.5 * (v1 * v1 - v0 * v0);
  }
  out.points[n - 1].acceleration = n > 1 ? out.points[n - 2].acceleration : 0.0;
  const double v = std::max(0.0, odometry.linear_x);
  CapBehindLead(out, v, LeadAt(odometry.stamp, ego.s, v), publisher_);
  return out;
}

}  // namespace slipstream
