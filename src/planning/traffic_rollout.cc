#include "planning/traffic_rollout.h"

#include <algorithm>
#include <cmath>

#include "geometry/angles.h"
#include "raceline/speed_profile.h"

namespace slipstream {

std::string Validate(const RolloutParams& p) {
  if (!(p.horizon > 0.0 && p.horizon <= 30.0)) return "horizon: must be in (0, 30] s";
  if (!(p.step > 0.0 && p.step <= p.horizon)) return "step: must be in (0, horizon] s";
  if (!(p.max_accel > 0.0 && p.max_accel <= 50.0)) return "max_accel: must be in (0, 50] m/s^2";
  if (!(p.max_decel > 0.0 && p.max_decel <= 50.0)) return "max_decel: must be in (0, 50] m/s^2";
  if (!(p.ego_length > 0.0 && p.ego_length <= 20.0)) return "ego_length: must be in (0, 20] m";
  if (!(p.ego_width > 0.0 && p.ego_width <= 5.0)) return "ego_width: must be in (0, 5] m";
  for (const auto& [name, value] :
       {std::pair{"follow_margin", p.follow_margin}, std::pair{"long_margin", p.long_margin},
        std::pair{"lat_margin", p.lat_margin}, std::pair{"limit_margin", p.limit_margin},
        std::pair{"max_sigma_margin", p.max_sigma_margin}}) {
    if (!(value >= 0.0 && value <= 50.0)) return std::string(name) + ": must be in [0, 50] m";
  }
  if (!(p.closing_time >= 0.0 && p.closing_time <= 10.0))
    return "closing_time: must be in [0, 10] s";
  if (!(p.sigma_weight >= 0.0 && p.sigma_weight <= 10.0)) return "sigma_weight: must be in [0, 10]";
  if (!(p.cut_in_time_gap >= 0.0 && p.cut_in_time_gap <= 10.0)) {
    return "cut_in_time_gap: must be in [0, 10] s";
  }
  if (!(p.error_settle_time > 0.0 && p.error_settle_time <= 10.0)) {
    return "error_settle_time: must be in (0, 10] s";
  }
  if (!(p.overspeed_margin >= 0.0 && p.overspeed_margin <= 100.0)) {
    return "overspeed_margin: must be in [0, 100] m/s";
  }
  return {};
}

double LongitudinalNeed(const RolloutParams& p, double half_lengths, double sigma_s,
                        double closing) {
  return half_lengths + p.long_margin + std::min(p.sigma_weight * sigma_s, p.max_sigma_margin) +
         p.closing_time * std::max(0.0, closing);
}

bool InCorridor(const LateralPlan& plan, const LineTable& table, double s, double d, double v,
                double ahead, double ego_speed, double half_width, double catch_gap,
                double horizon) {
  const double closing = ego_speed - v;
  const double reach =
      closing > 0.0 ? std::min(std::max(0.0, ahead - catch_gap) / closing, horizon) : horizon;
  // Where the ego is then (catch_gap behind the car when it catches it).
  const double meet = s - ahead + std::max(ego_speed, 0.0) * reach;
  return std::abs(d - PlanD(plan, table, meet)) < half_width;
}

void IntoCorridorSteps(const LateralPlan& plan, const LineTable& table, std::span<const double> s,
                       std::span<const double> d, double half_width, std::span<int> next) {
  int entry = -1;
  for (std::size_t k = s.size(); k-- > 0;) {
    if (std::abs(d[k] - PlanD(plan, table, s[k])) < half_width) entry = static_cast<int>(k);
    next[k] = entry;
  }
}

int FirstIntoCorridor(const LateralPlan& plan, const LineTable& table, std::span<const double> s,
                      std::span<const double> d, double half_width) {
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (std::abs(d[k] - PlanD(plan, table, s[k])) < half_width) return static_cast<int>(k);
  }
  return -1;
}

bool AheadWhenItMovesIn(int entry, double car_s, double ego_s, double ego_speed, double step,
                        double track_length) {
  if (entry < 0) return false;
  const double ego_then = ego_s + std::max(ego_speed, 0.0) * step * entry;
  return PeriodicDifference(car_s, ego_then, track_length) > 0.0;
}

RolloutResult Rollout(const LateralPlan& plan, const LineTable& table, const RolloutStart& ego,
                      std::span<const ObjectTimeline> objects, const RolloutParams& p,
                      const TrajectoryPublisherParams& publisher, RolloutScratch& scratch) {
  RolloutResult r;
  const int steps = static_cast<int>(std::floor(p.horizon / p.step + 1e-9));
  const double L = table.length;

  // The plan's speed limit ahead every 2 samples of the table, braked at max_decel before each
  // drop, and its grip speed (the overspeed check), as far as the car can get within the horizon;
  // and the first sample whose box is beyond the track limits.
  const double h = 2.0 * table.spacing;
  const double reach =
      std::max(ego.speed, 0.0) * p.horizon + 0.5 * p.max_accel * p.horizon * p.horizon;
  const auto samples = static_cast<std::size_t>(std::ceil(reach / h)) + 3;
  std::vector<double>& limit = scratch.limit;
  std::vector<double>& speed = scratch.speed;
  limit.resize(samples);
  speed.resize(samples);
  double limit_at = INFINITY;  // m ahead
  const double half_width = 0.5 * p.ego_width;
  for (std::size_t k = 0; k < samples; ++k) {
    const double s = ego.s + static_cast<double>(k) * h;
    speed[k] = PlanSpeedAt(plan, table, s);
    limit[k] = PlanGripSpeedAt(plan, table, s);
    if (std::isinf(limit_at)) {
      const double d = PlanD(plan, table, s);
      if (d + half_width > table.At(table.width_left, s) - p.limit_margin ||
          d - half_width < p.limit_margin - table.At(table.width_right, s)) {
        limit_at = static_cast<double>(k) * h;
      }
    }
  }
  for (std::size_t k = samples - 1; k-- > 0;) {
    speed[k] = std::min(speed[k], std::sqrt(speed[k + 1] * speed[k + 1] + 2.0 * p.max_decel * h));
  }
  const auto value_at = [&](const std::vector<double>& values, double ahead) {
    const double x = std::clamp(ahead / h, 0.0, static_cast<double>(samples - 1));
    const auto i = std::min(static_cast<std::size_t>(x), samples - 2);
    const double u = x - static_cast<double>(i);
    return values[i] + u * (values[i + 1] - values[i]);
  };

  std::vector<double>& start_lateral = scratch.start_lateral;
  start_lateral.assign(objects.size(), INFINITY);
  // The cars that move sideways over the horizon: where each comes into the plan's corridor.
  const auto width = static_cast<std::size_t>(steps) + 1;
  std::vector<int>& next_entry = scratch.next_entry;
  next_entry.assign(objects.size() * width, -1);
  for (std::size_t j = 0; j < objects.size(); ++j) {
    const ObjectTimeline& o = objects[j];
    const std::size_t n = std::min(o.s.size(), width);
    if (!p.follow_moving_in || n == 0 || std::abs(o.d[n - 1] - o.d[0]) < 0.05) continue;
    const double half_widths = 0.5 * (p.ego_width + o.width);
    IntoCorridorSteps(plan, table, std::span(o.s).first(n), std::span(o.d).first(n),
                      half_widths + p.follow_margin, std::span(next_entry).subspan(j * width, n));
  }
  double ahead = 0.0, v = std::max(0.0, ego.speed);
  for (int i = 0; i <= steps; ++i) {
    const double tau = i * p.step;
    const double s_e = WrapPeriodic(ego.s + ahead, L);
    const double d_e = PlanD(plan, table, s_e) +
                       ego.lateral_error * std::max(0.0, 1.0 - tau / p.error_settle_time);
    const double along = 1.0 - table.At(table.curvature, s_e) * d_e;  // ground m per centreline m
    const double rate_e = v / std::max(along, 0.1);
    if (ahead >= limit_at || v > value_at(limit, ahead) + p.overspeed_margin) {
      r.violation =
          ahead >= limit_at ? RolloutViolation::kTrackLimit : RolloutViolation::kOverspeed;
      r.violation_time = tau;
      return r;
    }
    // Each car: the check, and the nearest one ahead in the plan's corridor to follow.
    double lead_gap = INFINITY, lead_speed = 0.0;
    for (std::size_t j = 0; j < objects.size(); ++j) {
      const ObjectTimeline& o = objects[j];
      const auto at =
          static_cast<std::size_t>(std::min<long>(i, static_cast<long>(o.s.size()) - 1));
      const double ds = PeriodicDifference(o.s[at], s_e, L);
      const double dd = o.d[at] - d_e;
      const double half_lengths = 0.5 * (p.ego_length + o.length);
      const double half_widths = 0.5 * (p.ego_width + o.width);
      const double closing = ds > 0.0 ? rate_e - o.v_s[at] : o.v_s[at] - rate_e;
      const double long_need = LongitudinalNeed(p, half_lengths, o.sigma_s[at], closing);
      const double lat_need =
          half_widths + p.lat_margin + std::min(p.sigma_weight * o.sigma_d[at], p.max_sigma_margin);
      if (i == 0) start_lateral[j] = std::abs(dd) < lat_need ? 1.0 : 0.0;
      if (std::abs(ds) < 200.0) {
        r.min_clearance = std::min(
            r.min_clearance, std::max(std::abs(ds) - half_lengths, std::abs(dd) - half_widths));
      }
      if (i > 0 && std::abs(dd) < lat_need) {
        if (std::abs(ds) < long_need) {
          r.violation = RolloutViolation::kCollision;
        } else if (ds < 0.0 && start_lateral[j] == 0.0 &&
                   -ds - half_lengths < p.cut_in_time_gap * o.v_s[at]) {
          r.violation = RolloutViolation::kCutIn;
        }
        if (!r.feasible()) {
          r.object = o.id;
          r.violation_time = tau;
          return r;
        }
      }
      if (ds > 0.0 && ds - 0.5 * o.length < lead_gap) {
        const double v_o = o.v_s[at] * (1.0 - table.At(table.curvature, o.s[at]) * o.d[at]);
        const int entry = next_entry[j * width + std::min<std::size_t>(at, width - 1)];
        if (InCorridor(plan, table, o.s[at], o.d[at], v_o, ds, v, half_widths + p.follow_margin,
                       long_need, p.horizon - tau) ||
            (entry > static_cast<int>(at) &&
             AheadWhenItMovesIn(entry - static_cast<int>(at), o.s[static_cast<std::size_t>(entry)],
                                s_e, v, p.step, L))) {
          lead_gap = ds - 0.5 * o.length;
          lead_speed = v_o;
        }
      }
    }
    if (i == 0 && std::isfinite(lead_gap)) {
      r.lead_present = true;
      r.lead_gap = lead_gap;
      r.lead_speed = lead_speed;
    }
    if (i == steps) break;
    double v_cmd = value_at(speed, ahead);
    if (std::isfinite(lead_gap)) {
      v_cmd = std::min(v_cmd, GapSpeedLimit({true, lead_gap, lead_speed}, publisher));
    }
    // What the tires leave for braking and driving after cornering on the plan here (the lines'
    // limits; on a transition its bend too — the friction ellipse): at the limit in a turn the
    // car brakes at ~1 m/s², not max_decel.
    LinePoint here;
    here.ds = table.spacing;
    here.curvature = PlanCurvatureAt(plan, table, s_e);
    here.banking = table.At(table.banking, s_e);
    here.grade = table.At(table.grade, s_e);
    const double v2 = v * v;
    const double decel = std::clamp(DecelerationLimit(here, v2, table.profile), 0.0, p.max_decel);
    const double accel = std::clamp(AccelerationLimit(here, v2, table.profile), 0.0, p.max_accel);
    const double v_next = v + std::clamp(v_cmd - v, -decel * p.step, accel * p.step);
    ahead += 0.5 * (v + v_next) * p.step / std::max(along, 0.1);
    v = std::max(0.0, v_next);
  }
  r.progress = ahead;
  r.end_speed = v;
  return r;
}

}  // namespace slipstream
