#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/npc.h"
#include "sim/scenario.h"

namespace slipstream {

/// How an NPC's route is given in a scenario file.
enum class NpcSource {
  kCompetitionCsv,  ///< `x,y,z,rx,ry,rz,speed`, Unity coordinates (the competition's npc*.csv)
  kMapCsv,          ///< `x,y,speed` in the map frame
  kLane,            ///< a lane offset d(s) from the centerline with a speed profile v(s)
};

struct NpcSpec {
  std::string name;
  NpcSource source = NpcSource::kLane;
  std::string file;      ///< CSV sources: a path (relative to the scenario file) or builtin:NAME
  LaneRouteSpec route;   ///< kLane
  double start_s = 0.0;  ///< CSV sources: where along the path it starts, m
  double length = 4.9;
  double width = 1.9;
};

/// The ego's start: a map-frame pose, or a Frenet position (heading along the track).
struct EgoStartSpec {
  std::optional<double> x, y;
  std::optional<double> s, d;
  std::optional<double> yaw_deg;  ///< default: the track's heading there
  double speed = 0.0;
};

/// A scenario as written in its YAML file (docs/formats.md, "Scenario files"), before files are
/// read.
struct ScenarioSpec {
  std::string name;
  std::string map = "builtin:ims";  ///< Lanelet2 map (or builtin:ims); exclusive with `track`
  std::string track;                ///< TUM CSV
  std::optional<std::pair<double, double>> map_origin;         ///< lat, lon (deg)
  std::optional<std::pair<double, double>> map_origin_offset;  ///< dlat, dlon (deg)
  std::string vehicle = "builtin:dallara-av21";  ///< vehicle YAML (or builtin:dallara-av21)
  EgoStartSpec ego;
  std::vector<NpcSpec> npcs;
  std::uint64_t seed = 0;
  double time_limit = 300.0;
  double odometry_rate = 50.0;
  OdometryNoise odometry_noise;
  double physics_rate = 500.0;
  double contact_penalty = 5.0;
};

}  // namespace slipstream
