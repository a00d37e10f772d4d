#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "geometry/vec2.h"
#include "track/track.h"

namespace slipstream {

/// The predetermined route of an NPC: a polyline in the map frame with a speed at every point, as
/// LGSVL's waypoint-following NPCs had. NPCs are kinematic path followers (like LGSVL's): they move
/// along this path at its speed, not through the vehicle model.
struct NpcPath {
  std::vector<Vec2> points;
  std::vector<double> speeds;  ///< m/s at each point
  std::vector<double> s;       ///< arc length of each point along the path, from 0
  std::vector<double> yaw;     ///< heading of each segment (point i to i + 1)
  bool loop = false;           ///< after the last point, start again at the first
};

/// Fills NpcPath::s and NpcPath::yaw. Throws InputError naming `name` if fewer than 2 points, a
/// point is not within 1e7 m of the origin, a speed is negative or not finite, or two consecutive
/// points coincide.
void FinishNpcPath(NpcPath& path, const std::string& name);

/// The competition's NPC CSV: header `x,y,z,rx,ry,rz,speed`, LGSVL/Unity coordinates (y up), so
/// Unity (x, z) is the map's (x, y).
NpcPath ParseCompetitionNpcCsv(std::string_view text, const std::string& name);
/// A map-frame CSV: `x,y,speed` (m, m, m/s).
NpcPath ParseMapNpcCsv(std::string_view text, const std::string& name);

/// A lane change of a lane-offset NPC: starting `at` metres along its route it moves to `offset`
/// over `length` metres (a cosine blend, so the path stays C1).
struct LaneChange {
  double at = 0.0;
  double offset = 0.0;
  double length = 150.0;
};

/// A route at lateral offset d(s) from the track's centerline (> 0 left), starting at track arc
/// length `start_s`, `laps` laps long, with a piecewise-linear speed profile over the distance from
/// the start (pairs of (distance m, speed m/s), held constant past the last pair). All distances
/// (speed profile, lane changes) are measured along the centerline from start_s.
struct LaneRouteSpec {
  double start_s = 0.0;
  double offset = 0.0;
  std::vector<std::pair<double, double>> speed_profile = {{0.0, 30.0}};
  std::vector<LaneChange> lane_changes;
  double laps = 1.2;
};
NpcPath MakeLaneRoute(const Track& track, const LaneRouteSpec& spec, const std::string& name);

struct NpcPose {
  Vec2 position;
  double yaw = 0.0;
};

/// Where an NPC is along its path and whether it has stopped (RULE_EN.md: an NPC whose own front
/// touched another car stops on the spot for good).
struct NpcState {
  double s = 0.0;
  double speed = 0.0;
  NpcPose pose;             ///< NpcPoseAt(path, s), kept with the state
  std::size_t segment = 0;  ///< the path segment holding s (a search hint)
  bool stopped = false;
  bool finished = false;  ///< reached the end of a non-looping path
};

/// The state of an NPC standing at `s` on its path.
NpcState NpcStateAt(const NpcPath& path, double s);

/// Moves the NPC along its path for dt at the path's speed (the speed at its current point).
NpcState AdvanceNpc(const NpcState& state, const NpcPath& path, double dt);
NpcPose NpcPoseAt(const NpcPath& path, double s);
double NpcSpeedAt(const NpcPath& path, double s);

}  // namespace slipstream
