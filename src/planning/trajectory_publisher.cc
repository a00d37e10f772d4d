#include "planning/trajectory_publisher.h"

#include <algorithm>
#include <cmath>

namespace slipstream {

std::string Validate(const TrajectoryPublisherParams& p) {
  if (p.points < 2 || p.points > 5000) return "points: must be 2..5000";
  if (!(p.standstill_gap >= 0.0)) return "standstill_gap: must be >= 0 m";
  if (!(p.time_gap >= 0.0)) return "time_gap: must be >= 0 s";
  if (!(p.gap_gain > 0.0)) return "gap_gain: must be > 0";
  if (!(p.max_decel > 0.0)) return "max_decel: must be > 0";
  return {};
}

double ShiftAt(const PathShift& shift, double distance, double ego_speed) {
  const double slope = shift.lateral_rate / std::max(ego_speed, 5.0);
  const double change = shift.target - shift.at_ego;
  return shift.at_ego + std::copysign(std::min(std::abs(change), slope * distance), change);
}

double GapSpeedLimit(const LeadVehicle& lead, const TrajectoryPublisherParams& params) {
  if (!lead.present) return INFINITY;
  const double desired = params.standstill_gap + params.time_gap * lead.speed;
  return std::max(0.0, lead.speed + params.gap_gain * (lead.gap - desired));
}

msgs::Trajectory PublishTrajectory(const LanePath& lane, const Vec2& ego_base, double ego_speed,
                                   const LeadVehicle& lead, const TrajectoryPublisherParams& params,
                                   long& hint, const PathShift& shift) {
  const std::size_t n = lane.points.size();
  const std::size_t start = NearestPathIndex(lane, ego_base, hint);
  hint = static_cast<long>(start);
  msgs::Trajectory out;
  out.spacing = lane.spacing;
  out.points.resize(static_cast<std::size_t>(params.points));
  for (std::size_t k = 0; k < out.points.size(); ++k) {
    msgs::TrajectoryPoint q = lane.points[(start + k) % n];
    if (shift.at_ego != 0.0 || shift.target != 0.0) {
      const double s = static_cast<double>(k) * lane.spacing;
      const double offset = ShiftAt(shift, s, ego_speed);
      const double nx = -std::sin(q.yaw), ny = std::cos(q.yaw);
      q.x += offset * nx;
      q.y += offset * ny;
      // On the ramp the path turns by its slope.
      const double slope = shift.lateral_rate / std::max(ego_speed, 5.0);
      const double change = shift.target - shift.at_ego;
      if (slope * s < std::abs(change)) q.yaw += std::copysign(std::atan(slope), change);
    }
    out.points[k] = q;
  }
  CapBehindLead(out, ego_speed, lead, params);
  return out;
}

void CapBehindLead(msgs::Trajectory& trajectory, double ego_speed, const LeadVehicle& lead,
                   const TrajectoryPublisherParams& params) {
  // Speed cap behind the lead: reached after the gap closes at no more than max_decel.
  const double cap = GapSpeedLimit(lead, params);
  if (!std::isfinite(cap)) return;
  for (std::size_t k = 0; k < trajectory.points.size(); ++k) {
    msgs::TrajectoryPoint& q = trajectory.points[k];
    // From the ego's speed down to the cap at max_decel, then the cap.
    const double s = static_cast<double>(k) * trajectory.spacing;
    const double reachable =
        std::sqrt(std::max(0.0, ego_speed * ego_speed - 2.0 * params.max_decel * s));
    const double limit = std::max(cap, std::min(ego_speed, reachable));
    if (limit < q.speed) {
      q.speed = limit;
      q.acceleration = std::min(q.acceleration, limit > cap ? -params.max_decel : 0.0);
    }
  }
}

}  // namespace slipstream
