#include "sim/npc.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/csv.h"
#include "common/input_error.h"
#include "geometry/angles.h"

namespace slipstream {
namespace {

constexpr double kMaxNpcCoordinate = 1e7;  // m

// Segment index i with s[i] <= s < s[i+1] and the fraction along it; `hint` is where to look first
// (NPCs move less than a segment per physics step).
std::pair<std::size_t, double> Locate(const NpcPath& path, double s, std::size_t hint = 0) {
  const std::size_t last = path.s.size() - 2;
  std::size_t i = std::min(hint, last);
  if (path.s[i] <= s && (i == last || s < path.s[i + 1])) {
    // found at the hint
  } else if (i < last && path.s[i + 1] <= s && (i + 1 == last || s < path.s[i + 2])) {
    ++i;
  } else {
    const auto it = std::upper_bound(path.s.begin(), path.s.end(), s);
    i = it == path.s.begin() ? 0 : static_cast<std::size_t>(it - path.s.begin()) - 1;
    i = std::min(i, last);
  }
  const double len = path.s[i + 1] - path.s[i];
  return {i, std::clamp((s - path.s[i]) / len, 0.0, 1.0)};
}

NpcPose PoseOnSegment(const NpcPath& path, std::size_t i, double t) {
  // Heading blends into the next segment's over the second half of each, so that it does not jump
  // at the waypoints.
  const double yaw_here = path.yaw[i];
  const double yaw_next = i + 1 < path.yaw.size() ? path.yaw[i + 1] : yaw_here;
  const double w = std::max(0.0, t - 0.5);
  return {path.points[i] + (path.points[i + 1] - path.points[i]) * t,
          yaw_here + WrapAngle(yaw_next - yaw_here) * w};
}

double WrapOnPath(const NpcPath& path, double s) {
  return path.loop ? WrapPeriodic(s, path.s.back()) : std::clamp(s, 0.0, path.s.back());
}

NpcPath FromTable(const CsvTable& table, const std::string& name, std::size_t expected_columns,
                  std::size_t x_col, std::size_t y_col, std::size_t speed_col, const char* format) {
  if (table.rows.empty()) throw InputError(fmt::format("{}: no rows (expected {})", name, format));
  if (table.rows.front().size() != expected_columns) {
    throw InputError(fmt::format("{}:{}: {} columns, expected {}", name, table.lines.front(),
                                 table.rows.front().size(), format));
  }
  NpcPath path;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& row = table.rows[i];
    for (const double v : row) {
      if (!std::isfinite(v))
        throw InputError(fmt::format("{}:{}: values must be finite", name, table.lines[i]));
    }
    if (row[speed_col] < 0.0) {
      throw InputError(
          fmt::format("{}:{}: speed must be >= 0, got {}", name, table.lines[i], row[speed_col]));
    }
    path.points.push_back({row[x_col], row[y_col]});
    path.speeds.push_back(row[speed_col]);
  }
  FinishNpcPath(path, name);
  return path;
}

}  // namespace

void FinishNpcPath(NpcPath& path, const std::string& name) {
  if (path.points.size() < 2 || path.speeds.size() != path.points.size()) {
    throw InputError(
        fmt::format("{}: an NPC path needs at least 2 points with a speed each", name));
  }
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    // A map frame spans a few km; 1e7 m (10,000 km) keeps every distance and arc length finite.
    const Vec2& p = path.points[i];
    if (!(std::abs(p.x) <= kMaxNpcCoordinate && std::abs(p.y) <= kMaxNpcCoordinate)) {
      throw InputError(fmt::format("{}: point {} ({}, {}) is not within {:g} m of the origin", name,
                                   i + 1, p.x, p.y, kMaxNpcCoordinate));
    }
  }
  path.s.assign(path.points.size(), 0.0);
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const double step = Distance(path.points[i], path.points[i - 1]);
    if (!(step > 1e-6)) {
      throw InputError(fmt::format("{}: points {} and {} coincide", name, i, i + 1));
    }
    path.s[i] = path.s[i - 1] + step;
  }
  path.yaw.resize(path.points.size() - 1);
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    const Vec2 d = path.points[i + 1] - path.points[i];
    path.yaw[i] = std::atan2(d.y, d.x);
  }
  for (std::size_t i = 0; i < path.speeds.size(); ++i) {
    if (!std::isfinite(path.speeds[i]) || path.speeds[i] < 0.0) {
      throw InputError(fmt::format("{}: speed at point {} must be finite and >= 0, got {}", name,
                                   i + 1, path.speeds[i]));
    }
  }
}

NpcPath ParseCompetitionNpcCsv(std::string_view text, const std::string& name) {
  return FromTable(ParseNumericCsv(text, name), name, 7, 0, 2, 6, "x,y,z,rx,ry,rz,speed (Unity)");
}

NpcPath ParseMapNpcCsv(std::string_view text, const std::string& name) {
  return FromTable(ParseNumericCsv(text, name), name, 3, 0, 1, 2, "x,y,speed");
}

NpcPath MakeLaneRoute(const Track& track, const LaneRouteSpec& spec, const std::string& name) {
  if (!(spec.laps > 0.0) || spec.speed_profile.empty()) {
    throw InputError(fmt::format("{}: a lane route needs laps > 0 and a speed profile", name));
  }
  const double total = spec.laps * track.Length();
  constexpr double kSpacing = 1.0;
  NpcPath path;
  const auto offset_at = [&](double dist) {
    double d = spec.offset;
    for (const LaneChange& change : spec.lane_changes) {
      if (dist <= change.at) break;
      const double t = std::clamp((dist - change.at) / change.length, 0.0, 1.0);
      d = d + (change.offset - d) * 0.5 * (1.0 - std::cos(kPi * t));
    }
    return d;
  };
  const auto speed_at = [&](double dist) {
    const auto& prof = spec.speed_profile;
    if (dist <= prof.front().first) return prof.front().second;
    for (std::size_t i = 1; i < prof.size(); ++i) {
      if (dist <= prof[i].first) {
        const double t = (dist - prof[i - 1].first) / (prof[i].first - prof[i - 1].first);
        return prof[i - 1].second + t * (prof[i].second - prof[i - 1].second);
      }
    }
    return prof.back().second;
  };
  for (double dist = 0.0; dist <= total; dist += kSpacing) {
    const double s = spec.start_s + dist;
    const double d = offset_at(dist);
    if (d > track.WidthLeft(s) || -d > track.WidthRight(s)) {
      throw InputError(fmt::format("{}: offset {:.2f} m at track s = {:.1f} m is off the track",
                                   name, d, WrapPeriodic(s, track.Length())));
    }
    path.points.push_back(track.ToMap(s, d));
    path.speeds.push_back(speed_at(dist));
  }
  FinishNpcPath(path, name);
  return path;
}

double NpcSpeedAt(const NpcPath& path, double s) {
  const auto [i, t] = Locate(path, WrapOnPath(path, s));
  return path.speeds[i] + t * (path.speeds[i + 1] - path.speeds[i]);
}

NpcPose NpcPoseAt(const NpcPath& path, double s) {
  const auto [i, t] = Locate(path, WrapOnPath(path, s));
  return PoseOnSegment(path, i, t);
}

NpcState NpcStateAt(const NpcPath& path, double s) {
  NpcState state;
  state.s = s;
  state.speed = NpcSpeedAt(path, s);
  state.pose = NpcPoseAt(path, s);
  return state;
}

NpcState AdvanceNpc(const NpcState& state, const NpcPath& path, double dt) {
  NpcState next = state;
  if (state.stopped || state.finished) {
    next.speed = 0.0;
    return next;
  }
  const auto [i0, t0] = Locate(path, state.s, state.segment);
  next.speed = path.speeds[i0] + t0 * (path.speeds[i0 + 1] - path.speeds[i0]);
  next.s = state.s + next.speed * dt;
  if (!path.loop && next.s >= path.s.back()) {
    next.s = path.s.back();
    next.finished = true;
    next.speed = 0.0;
  } else if (path.loop) {
    next.s = WrapPeriodic(next.s, path.s.back());
  }
  const auto [i1, t1] = Locate(path, next.s, i0);
  next.segment = i1;
  next.pose = PoseOnSegment(path, i1, t1);
  return next;
}

}  // namespace slipstream
