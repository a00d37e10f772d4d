#include "io/scenario_yaml.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "common/input_error.h"
#include "common/text_file.h"
#include "data/embedded_data.h"
#include "geometry/angles.h"
#include "io/vehicle_yaml.h"
#include "io/yaml_reader.h"
#include "track/builtin_tracks.h"
#include "track/lanelet2_map.h"
#include "track/tum_csv.h"

namespace slipstream {
namespace {

constexpr const char* kBuiltinPrefix = "builtin:";

struct BuiltinFile {
  const char* name;
  const char* data_path;
};
constexpr BuiltinFile kBuiltinFiles[] = {
    {"ims", "maps/aichallenge2021/IndianapolisMotorSpeedway.osm"},
    {"dallara-av21", "vehicles/dallara_av21.yaml"},
};
constexpr BuiltinFile kBuiltinScenarios[] = {
    {"aichallenge2021-train", "scenarios/aichallenge2021-train/scenario.yaml"},
    {"blind-zone", "scenarios/blind-zone/scenario.yaml"},
};

std::pair<double, double> Pair(const YamlReader& r, std::string_view key) {
  const YAML::Node n = r.Node(key);
  if (!n.IsSequence() || n.size() != 2) r.Fail(key, "must be a list of two numbers [a, b]");
  try {
    const double a = n[0].as<double>(), b = n[1].as<double>();
    if (!std::isfinite(a) || !std::isfinite(b)) r.Fail(key, "must be finite");
    return {a, b};
  } catch (const YAML::Exception&) {
    r.Fail(key, "must be a list of two numbers [a, b]");
  }
}

void RequirePositive(const YamlReader& r, std::string_view key, double v) {
  if (!(v > 0.0)) r.Fail(key, fmt::format("must be > 0, got {}", v));
}
void RequireNonNegative(const YamlReader& r, std::string_view key, double v) {
  if (!(v >= 0.0)) r.Fail(key, fmt::format("must be >= 0, got {}", v));
}

NpcSpec ParseNpc(const std::string& file, const YAML::Node& node, int index) {
  const std::string path = fmt::format("npcs[{}]", index);
  const YamlReader r(file, node, path,
                     {"name", "csv", "map_csv", "lane", "start_s", "length", "width"});
  NpcSpec npc;
  npc.name = r.String("name", fmt::format("npc{}", index + 1));
  const int sources = static_cast<int>(r.Has("csv")) + static_cast<int>(r.Has("map_csv")) +
                      static_cast<int>(r.Has("lane"));
  if (sources != 1)
    r.Fail("name",
           "needs exactly one route: csv (competition, Unity), map_csv (x,y,speed) or lane");
  npc.length = r.Number("length", npc.length);
  npc.width = r.Number("width", npc.width);
  RequirePositive(r, "length", npc.length);
  RequirePositive(r, "width", npc.width);
  npc.start_s = r.Number("start_s", 0.0);
  RequireNonNegative(r, "start_s", npc.start_s);
  if (r.Has("csv")) {
    npc.source = NpcSource::kCompetitionCsv;
    npc.file = r.String("csv");
  } else if (r.Has("map_csv")) {
    npc.source = NpcSource::kMapCsv;
    npc.file = r.String("map_csv");
  } else {
    npc.source = NpcSource::kLane;
    const YamlReader lane = r.Child("lane", {"start_s", "offset", "laps", "speed", "lane_changes"});
    npc.route.start_s = lane.Number("start_s");
    npc.route.offset = lane.Number("offset");
    npc.route.laps = lane.Number("laps", 1.3);
    RequirePositive(lane, "laps", npc.route.laps);
    const YAML::Node speed = lane.Node("speed");
    if (!speed)
      lane.Fail("speed", "is required: a number (m/s) or a list of [distance m, speed m/s] pairs");
    npc.route.speed_profile.clear();
    if (speed.IsScalar()) {
      npc.route.speed_profile.push_back({0.0, lane.Number("speed")});
    } else if (speed.IsSequence() && speed.size() > 0) {
      for (std::size_t i = 0; i < speed.size(); ++i) {
        const YAML::Node p = speed[i];
        try {
          if (!p.IsSequence() || p.size() != 2) throw YAML::Exception(p.Mark(), "pair");
          npc.route.speed_profile.push_back({p[0].as<double>(), p[1].as<double>()});
        } catch (const YAML::Exception&) {
          lane.FailAt(p, lane.Field("speed") + fmt::format("[{}]", i),
                      "must be a [distance m, speed m/s] pair");
        }
      }
    } else {
      lane.Fail("speed", "must be a number (m/s) or a list of [distance m, speed m/s] pairs");
    }
    for (std::size_t i = 0; i < npc.route.speed_profile.size(); ++i) {
      const auto [d, v] = npc.route.speed_profile[i];
      if (!std::isfinite(d) || !std::isfinite(v) || v < 0.0) {
        lane.Fail("speed", fmt::format("speeds must be finite and >= 0, got {} at {} m", v, d));
      }
      if (i > 0 && !(d > npc.route.speed_profile[i - 1].first)) {
        lane.Fail("speed", "distances must increase");
      }
    }
    if (lane.Has("lane_changes")) {
      const YAML::Node changes = lane.Node("lane_changes");
      if (!changes.IsSequence()) lane.Fail("lane_changes", "must be a list");
      for (std::size_t i = 0; i < changes.size(); ++i) {
        const YamlReader c(file, changes[i], lane.Field("lane_changes") + fmt::format("[{}]", i),
                           {"at", "offset", "length"});
        LaneChange change;
        change.at = c.Number("at");
        change.offset = c.Number("offset");
        change.length = c.Number("length", change.length);
        RequirePositive(c, "length", change.length);
        if (!npc.route.lane_changes.empty() && change.at < npc.route.lane_changes.back().at) {
          c.Fail("at", "lane changes must be in order of distance");
        }
        npc.route.lane_changes.push_back(change);
      }
    }
  }
  return npc;
}

std::string ReadReferenced(const ScenarioLocation& location, const std::string& ref,
                           const std::string& scenario_file) {
  if (ref.rfind(kBuiltinPrefix, 0) == 0) {
    const std::string name = ref.substr(std::string(kBuiltinPrefix).size());
    for (const BuiltinFile& f : kBuiltinFiles) {
      if (name == f.name) return std::string(*EmbeddedDataFile(f.data_path));
    }
    throw InputError(fmt::format("{}: unknown built-in '{}'", scenario_file, ref));
  }
  if (location.embedded) {
    const auto text = EmbeddedDataFile(location.dir + "/" + ref);
    if (!text) throw InputError(fmt::format("{}: no embedded file '{}'", scenario_file, ref));
    return std::string(*text);
  }
  const std::filesystem::path path = std::filesystem::path(ref).is_absolute()
                                         ? std::filesystem::path(ref)
                                         : std::filesystem::path(location.dir) / ref;
  return ReadTextFile(path.string());
}

std::string RefName(const ScenarioLocation& location, const std::string& ref) {
  if (ref.rfind(kBuiltinPrefix, 0) == 0 || location.embedded) return ref;
  return (std::filesystem::path(location.dir) / ref).string();
}

}  // namespace

ScenarioSpec ParseScenarioYaml(std::string_view text, const std::string& file) {
  const YAML::Node root = ParseYaml(text, file);
  const YamlReader r(file, root, "",
                     {"name", "map", "track", "map_origin", "map_origin_offset", "vehicle", "ego",
                      "npcs", "seed", "time_limit", "odometry", "physics_rate", "contact_penalty"});
  ScenarioSpec spec;
  spec.name = r.String("name");
  if (r.Has("map") && r.Has("track"))
    r.Fail("track", "give either map (Lanelet2) or track (TUM CSV), not both");
  spec.map = r.String("map", r.Has("track") ? "" : "builtin:ims");
  spec.track = r.String("track", "");
  if (r.Has("map_origin")) spec.map_origin = Pair(r, "map_origin");
  if (r.Has("map_origin_offset")) spec.map_origin_offset = Pair(r, "map_origin_offset");
  spec.vehicle = r.String("vehicle", spec.vehicle);
  const double seed = r.Number("seed", 0.0);
  if (seed < 0.0 || seed != std::floor(seed) || seed > 9.0e15)
    r.Fail("seed", "must be a whole number >= 0");
  spec.seed = static_cast<std::uint64_t>(seed);
  spec.time_limit = r.Number("time_limit", spec.time_limit);
  RequirePositive(r, "time_limit", spec.time_limit);
  spec.physics_rate = r.Number("physics_rate", spec.physics_rate);
  if (spec.physics_rate < 500.0)
    r.Fail("physics_rate", fmt::format("must be >= 500 Hz, got {}", spec.physics_rate));
  spec.contact_penalty = r.Number("contact_penalty", spec.contact_penalty);
  RequireNonNegative(r, "contact_penalty", spec.contact_penalty);
  if (r.Has("odometry")) {
    const YamlReader o =
        r.Child("odometry", {"rate", "position_noise", "yaw_noise", "speed_noise"});
    spec.odometry_rate = o.Number("rate", spec.odometry_rate);
    if (!(spec.odometry_rate > 0.0) || spec.odometry_rate > spec.physics_rate) {
      o.Fail("rate", fmt::format("must be in (0, physics_rate], got {}", spec.odometry_rate));
    }
    spec.odometry_noise.position = o.Number("position_noise", 0.0);
    spec.odometry_noise.yaw = o.Number("yaw_noise", 0.0);
    spec.odometry_noise.speed = o.Number("speed_noise", 0.0);
    RequireNonNegative(o, "position_noise", spec.odometry_noise.position);
    RequireNonNegative(o, "yaw_noise", spec.odometry_noise.yaw);
    RequireNonNegative(o, "speed_noise", spec.odometry_noise.speed);
  }
  if (!r.Has("ego")) r.Fail("ego", "is required: {x, y} or {s, d}, optional yaw_deg and speed");
  const YamlReader e = r.Child("ego", {"x", "y", "s", "d", "yaw_deg", "speed"});
  const bool xy = e.Has("x") || e.Has("y");
  const bool sd = e.Has("s") || e.Has("d");
  if (xy == sd) e.Fail("x", "give the start either as x, y (map frame) or as s, d (on the track)");
  if (xy) {
    spec.ego.x = e.Number("x");
    spec.ego.y = e.Number("y");
  } else {
    spec.ego.s = e.Number("s");
    spec.ego.d = e.Number("d", 0.0);
  }
  if (e.Has("yaw_deg")) spec.ego.yaw_deg = e.Number("yaw_deg");
  spec.ego.speed = e.Number("speed", 0.0);
  RequireNonNegative(e, "speed", spec.ego.speed);
  if (r.Has("npcs")) {
    const YAML::Node npcs = r.Node("npcs");
    if (!npcs.IsSequence()) r.Fail("npcs", "must be a list");
    for (std::size_t i = 0; i < npcs.size(); ++i)
      spec.npcs.push_back(ParseNpc(file, npcs[i], static_cast<int>(i)));
  }
  return spec;
}

std::string FormatScenarioYaml(const ScenarioSpec& spec) {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << spec.name;
  if (!spec.track.empty()) {
    out << YAML::Key << "track" << YAML::Value << spec.track;
  } else {
    out << YAML::Key << "map" << YAML::Value << spec.map;
  }
  if (spec.map_origin) {
    out << YAML::Key << "map_origin" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << spec.map_origin->first << spec.map_origin->second << YAML::EndSeq;
  }
  if (spec.map_origin_offset) {
    out << YAML::Key << "map_origin_offset" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << spec.map_origin_offset->first << spec.map_origin_offset->second << YAML::EndSeq;
  }
  out << YAML::Key << "vehicle" << YAML::Value << spec.vehicle;
  out << YAML::Key << "seed" << YAML::Value << spec.seed;
  out << YAML::Key << "time_limit" << YAML::Value << spec.time_limit;
  out << YAML::Key << "physics_rate" << YAML::Value << spec.physics_rate;
  out << YAML::Key << "contact_penalty" << YAML::Value << spec.contact_penalty;
  out << YAML::Key << "odometry" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "rate" << YAML::Value << spec.odometry_rate << YAML::Key << "position_noise" << YAML::Value
      << spec.odometry_noise.position << YAML::Key << "yaw_noise" << YAML::Value
      << spec.odometry_noise.yaw << YAML::Key << "speed_noise" << YAML::Value
      << spec.odometry_noise.speed << YAML::EndMap;
  out << YAML::Key << "ego" << YAML::Value << YAML::Flow << YAML::BeginMap;
  if (spec.ego.x)
    out << YAML::Key << "x" << YAML::Value << *spec.ego.x << YAML::Key << "y" << YAML::Value
        << *spec.ego.y;
  if (spec.ego.s)
    out << YAML::Key << "s" << YAML::Value << *spec.ego.s << YAML::Key << "d" << YAML::Value
        << spec.ego.d.value_or(0.0);
  if (spec.ego.yaw_deg) out << YAML::Key << "yaw_deg" << YAML::Value << *spec.ego.yaw_deg;
  if (spec.ego.speed > 0.0) out << YAML::Key << "speed" << YAML::Value << spec.ego.speed;
  out << YAML::EndMap;
  out << YAML::Key << "npcs" << YAML::Value << YAML::BeginSeq;
  for (const NpcSpec& npc : spec.npcs) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << npc.name;
    if (npc.source == NpcSource::kLane) {
      const LaneRouteSpec& route = npc.route;
      out << YAML::Key << "lane" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "start_s" << YAML::Value << route.start_s;
      out << YAML::Key << "offset" << YAML::Value << route.offset;
      out << YAML::Key << "laps" << YAML::Value << route.laps;
      out << YAML::Key << "speed" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const auto& [d, v] : route.speed_profile)
        out << YAML::Flow << YAML::BeginSeq << d << v << YAML::EndSeq;
      out << YAML::EndSeq;
      if (!route.lane_changes.empty()) {
        out << YAML::Key << "lane_changes" << YAML::Value << YAML::BeginSeq;
        for (const LaneChange& c : route.lane_changes) {
          out << YAML::Flow << YAML::BeginMap << YAML::Key << "at" << YAML::Value << c.at
              << YAML::Key << "offset" << YAML::Value << c.offset << YAML::Key << "length"
              << YAML::Value << c.length << YAML::EndMap;
        }
        out << YAML::EndSeq;
      }
      out << YAML::EndMap;
    } else {
      out << YAML::Key << (npc.source == NpcSource::kCompetitionCsv ? "csv" : "map_csv")
          << YAML::Value << npc.file;
      if (npc.start_s > 0.0) out << YAML::Key << "start_s" << YAML::Value << npc.start_s;
    }
    out << YAML::Key << "length" << YAML::Value << npc.length << YAML::Key << "width" << YAML::Value
        << npc.width;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

Track BuildScenarioTrack(const ScenarioSpec& spec, const ScenarioLocation& location,
                         const std::string& file) {
  if (!spec.track.empty()) {
    return BuildTrack(
        ParseTumTrack(ReadReferenced(location, spec.track, file), RefName(location, spec.track)));
  }
  if (spec.map == "builtin:ims" && !spec.map_origin) return BuiltinImsTrack();
  Lanelet2Options options;
  if (spec.map_origin) options.origin = GeoOrigin{spec.map_origin->first, spec.map_origin->second};
  if (spec.map_origin_offset) {
    options.origin_offset_lat_deg = spec.map_origin_offset->first;
    options.origin_offset_lon_deg = spec.map_origin_offset->second;
  }
  return BuildTrack(ParseLanelet2Loop(ReadReferenced(location, spec.map, file),
                                      RefName(location, spec.map), options));
}

Scenario ResolveScenarioOn(const Track& track, const ScenarioSpec& spec,
                           const ScenarioLocation& location, const std::string& file) {
  Scenario s;
  s.name = spec.name;
  s.vehicle = ParseVehicleYaml(ReadReferenced(location, spec.vehicle, file),
                               RefName(location, spec.vehicle));
  s.seed = spec.seed;
  s.time_limit = spec.time_limit;
  s.odometry_rate = spec.odometry_rate;
  s.odometry_noise = spec.odometry_noise;
  s.physics_rate = spec.physics_rate;
  s.contact_penalty = spec.contact_penalty;

  // Ego start.
  Vec2 start;
  if (spec.ego.x) {
    start = {*spec.ego.x, *spec.ego.y};
  } else {
    start = track.ToMap(*spec.ego.s, spec.ego.d.value_or(0.0));
  }
  const FrenetPoint f = track.ToFrenet(start);
  if (!track.Contains(f)) {
    throw InputError(
        fmt::format("{}: ego: start ({:.2f}, {:.2f}) is off the track (d = {:.2f} m, limits "
                    "[-{:.2f}, {:.2f}] m at s = {:.1f} m)",
                    file, start.x, start.y, f.d, track.WidthRight(f.s), track.WidthLeft(f.s), f.s));
  }
  s.ego.position = start;
  s.ego.yaw = spec.ego.yaw_deg ? DegToRad(*spec.ego.yaw_deg) : track.Heading(f.s);
  s.ego.speed = spec.ego.speed;

  for (const NpcSpec& npc_spec : spec.npcs) {
    Npc npc;
    npc.name = npc_spec.name;
    npc.length = npc_spec.length;
    npc.width = npc_spec.width;
    npc.start_s = npc_spec.start_s;
    const std::string where = fmt::format("{}: npc {}", file, npc_spec.name);
    switch (npc_spec.source) {
      case NpcSource::kCompetitionCsv:
        npc.path = ParseCompetitionNpcCsv(ReadReferenced(location, npc_spec.file, file),
                                          RefName(location, npc_spec.file));
        break;
      case NpcSource::kMapCsv:
        npc.path = ParseMapNpcCsv(ReadReferenced(location, npc_spec.file, file),
                                  RefName(location, npc_spec.file));
        break;
      case NpcSource::kLane:
        npc.path = MakeLaneRoute(track, npc_spec.route, where);
        break;
    }
    if (npc.start_s > npc.path.s.back()) {
      throw InputError(fmt::format("{}: start_s {} is beyond the end of its path ({:.1f} m)", where,
                                   npc.start_s, npc.path.s.back()));
    }
    const Vec2 p = NpcPoseAt(npc.path, npc.start_s).position;
    if (!track.Contains(p)) {
      throw InputError(
          fmt::format("{}: starts off the track at ({:.2f}, {:.2f})", where, p.x, p.y));
    }
    s.npcs.push_back(std::move(npc));
  }
  return s;
}

LoadedScenario ResolveScenario(const ScenarioSpec& spec, const ScenarioLocation& location,
                               const std::string& file) {
  LoadedScenario loaded;
  loaded.spec = spec;
  loaded.track = BuildScenarioTrack(spec, location, file);
  loaded.scenario = ResolveScenarioOn(loaded.track, spec, location, file);
  return loaded;
}

std::vector<std::string> BuiltinScenarioNames() {
  std::vector<std::string> names;
  for (const BuiltinFile& f : kBuiltinScenarios) names.emplace_back(f.name);
  return names;
}

LoadedScenario LoadScenario(const std::string& name_or_file) {
  for (const BuiltinFile& f : kBuiltinScenarios) {
    if (name_or_file == f.name) {
      const std::string data_path = f.data_path;
      const std::string label = "built-in " + name_or_file;
      const ScenarioSpec spec = ParseScenarioYaml(*EmbeddedDataFile(data_path), label);
      return ResolveScenario(spec, {true, data_path.substr(0, data_path.rfind('/'))}, label);
    }
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(name_or_file, ec)) {
    std::string names;
    for (const BuiltinFile& f : kBuiltinScenarios)
      names += (names.empty() ? "" : ", ") + std::string(f.name);
    throw InputError(fmt::format("scenario '{}': not a built-in scenario ({}) and no such file",
                                 name_or_file, names));
  }
  const ScenarioSpec spec = ParseScenarioYaml(ReadTextFile(name_or_file), name_or_file);
  const std::string dir = std::filesystem::path(name_or_file).parent_path().string();
  return ResolveScenario(spec, {false, dir.empty() ? "." : dir}, name_or_file);
}

LoadedScenario LoadScenarioText(std::string_view yaml, const std::string& label) {
  return ResolveScenario(ParseScenarioYaml(yaml, label), {false, "."}, label);
}

}  // namespace slipstream
