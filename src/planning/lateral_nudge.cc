#include "planning/lateral_nudge.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace slipstream {

std::string Validate(const LateralNudgeParams& p) {
  if (!(p.clearance > 0.0 && p.clearance <= 10.0)) return "clearance: must be in (0, 10] m";
  if (!(p.range_ahead > 0.0)) return "range_ahead: must be > 0 m";
  if (!(p.range_behind >= 0.0)) return "range_behind: must be >= 0 m";
  if (!(p.max_offset >= 0.0)) return "max_offset: must be >= 0 m";
  if (!(p.lateral_rate > 0.0)) return "lateral_rate: must be > 0 m/s";
  if (!(p.lane_change_rate >= 0.0)) return "lane_change_rate: must be >= 0 m/s";
  if (!(p.held_up_margin >= 0.0)) return "held_up_margin: must be >= 0 m/s";
  if (p.min_points < 1) return "min_points: must be >= 1";
  if (!(p.max_tracking_offset >= 0.0)) return "max_tracking_offset: must be >= 0 m";
  if (!(p.edge_band >= 0.0)) return "edge_band: must be >= 0 m";
  if (!(p.limit_margin >= 0.0)) return "limit_margin: must be >= 0 m";
  if (!(p.lead_half_width > 0.0)) return "lead_half_width: must be > 0 m";
  return {};
}

std::string ToString(NudgeStatus status) {
  switch (status) {
    case NudgeStatus::kClear:
      return "clear";
    case NudgeStatus::kShifted:
      return "shifted";
    case NudgeStatus::kNoRoom:
      return "no-room";
  }
  return "?";
}

NudgeResult ComputeNudge(const NudgeInput& in, const LateralNudgeParams& p) {
  NudgeResult out;
  // The forbidden bands (lateral − c, lateral + c) of the points in range.
  std::vector<std::pair<double, double>> bands;
  bands.reserve(in.points.size());
  for (const PathPoint& q : in.points) {
    if (q.ahead < -p.range_behind || q.ahead > p.range_ahead || !std::isfinite(q.lateral)) continue;
    ++out.points_in_range;
    const double lateral = q.lateral - in.tracking_offset;  // as seen from the car's path
    bands.emplace_back(lateral - p.clearance, lateral + p.clearance);
  }
  int on_path = 0;
  for (const auto& [lo, hi] : bands) on_path += lo < 0.0 && hi > 0.0 ? 1 : 0;
  if (on_path < p.min_points) return out;

  // Merge the bands; the candidates are the ends of the merged band that holds 0 (any other
  // free shift is further from 0 than one of them).
  std::sort(bands.begin(), bands.end());
  double lo = bands.front().first, hi = bands.front().second;
  double left_end = NAN, right_end = NAN;
  const auto close = [&](double a, double b) {
    if (a < 0.0 && b > 0.0) {
      right_end = a;
      left_end = b;
    }
  };
  for (std::size_t i = 1; i < bands.size(); ++i) {
    if (bands[i].first < hi) {
      hi = std::max(hi, bands[i].second);
    } else {
      close(lo, hi);
      lo = bands[i].first;
      hi = bands[i].second;
    }
  }
  close(lo, hi);

  const double right_limit = std::max(in.room_right - in.tracking_offset, -p.max_offset);
  const double left_limit = std::min(in.room_left - in.tracking_offset, p.max_offset);
  const bool right_ok = right_end >= right_limit;
  const bool left_ok = left_end <= left_limit;
  if (!right_ok && !left_ok) {
    // Stay on the side already taken, as far from the car as allowed (back to the line would
    // steer into it, and across it crosses its path); the gap keeping brakes.
    out.status = NudgeStatus::kNoRoom;
    if (in.previous_offset < 0.0) out.offset = std::min(0.0, right_limit);
    if (in.previous_offset > 0.0) out.offset = std::max(0.0, left_limit);
    return out;
  }
  out.status = NudgeStatus::kShifted;
  if (right_ok && left_ok) {
    // Keep passing on the side already taken (a change of side mid-pass would cross the car's
    // path); otherwise the nearer end.
    if (in.previous_offset < 0.0) {
      out.offset = right_end;
    } else if (in.previous_offset > 0.0) {
      out.offset = left_end;
    } else {
      out.offset = -right_end <= left_end ? right_end : left_end;
    }
  } else {
    out.offset = right_ok ? right_end : left_end;
  }
  return out;
}

}  // namespace slipstream
