#include "race/race_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/input_error.h"
#include "race/score_json.h"

namespace slipstream {

LatencyStats Summarize(std::vector<double> values) {
  LatencyStats l;
  if (values.empty()) return l;
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (const double v : values) sum += v;
  l.samples = static_cast<int>(values.size());
  l.mean = sum / static_cast<double>(values.size());
  l.p99 = values[static_cast<std::size_t>(0.99 * static_cast<double>(values.size() - 1))];
  l.max = values.back();
  return l;
}

ErrorStats SummarizeAbsolute(std::vector<double> values) {
  ErrorStats e;
  if (values.empty()) return e;
  double sum = 0.0;
  for (double& v : values) {
    v = std::abs(v);
    sum += v;
  }
  std::sort(values.begin(), values.end());
  e.mean = sum / static_cast<double>(values.size());
  e.p95 = values[static_cast<std::size_t>(0.95 * static_cast<double>(values.size() - 1))];
  e.max = values.back();
  return e;
}

double RaceSummary::TimeOverFreeLap() const {
  return free_lap_finished ? score.time / free_lap_time : 0.0;
}

namespace {

nlohmann::ordered_json ErrorJson(const ErrorStats& e) {
  return {{"mean", e.mean}, {"p95", e.p95}, {"max", e.max}};
}

nlohmann::ordered_json LatencyJson(const LatencyStats& l) {
  return {{"mean", l.mean}, {"p99", l.p99}, {"max", l.max}, {"samples", l.samples}};
}

// Strict reads: the key must be there with the type asked for.
class Reader {
 public:
  explicit Reader(const nlohmann::json& j, std::string path = "") : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) Fail("", "must be an object");
  }
  double Number(const char* key) const {
    return Get(key, &nlohmann::json::is_number).get<double>();
  }
  int Integer(const char* key) const {
    return Get(key, &nlohmann::json::is_number_integer).get<int>();
  }
  std::int64_t Integer64(const char* key) const {
    return Get(key, &nlohmann::json::is_number_integer).get<std::int64_t>();
  }
  bool Boolean(const char* key) const { return Get(key, &nlohmann::json::is_boolean).get<bool>(); }
  std::string String(const char* key) const {
    return Get(key, &nlohmann::json::is_string).get<std::string>();
  }
  bool Has(const char* key) const { return j_.contains(key); }
  Reader Object(const char* key) const {
    return Reader(Get(key, &nlohmann::json::is_object), Path(key));
  }
  /// The objects of an array, each read as a Reader named key[i].
  std::vector<Reader> Objects(const char* key) const {
    const nlohmann::json& a = Get(key, &nlohmann::json::is_array);
    std::vector<Reader> out;
    for (std::size_t i = 0; i < a.size(); ++i) {
      out.emplace_back(a[i], fmt::format("{}[{}]", Path(key), i));
    }
    return out;
  }
  const nlohmann::json& json() const { return j_; }

 private:
  const nlohmann::json& Get(const char* key, bool (nlohmann::json::*is)() const noexcept) const {
    if (!j_.contains(key)) Fail(key, "is missing");
    const nlohmann::json& v = j_.at(key);
    if (!(v.*is)()) Fail(key, "has the wrong type");
    return v;
  }
  std::string Path(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void Fail(const char* key, const char* rule) const {
    throw InputError(fmt::format("race summary: {} {}", Path(key), rule));
  }
  const nlohmann::json& j_;
  std::string path_;
};

LatencyStats LatencyOf(const Reader& r) {
  return {r.Number("mean"), r.Number("p99"), r.Number("max"), r.Integer("samples")};
}

}  // namespace

nlohmann::ordered_json ToJson(const RaceSummary& s) {
  nlohmann::ordered_json j = ScoreJson(s.score);
  nlohmann::ordered_json contacts = nlohmann::ordered_json::array();
  for (const ContactRecord& c : s.contact_events) {
    contacts.push_back({{"time", c.time}, {"car", c.car}, {"x", c.x}, {"y", c.y}});
  }
  j["contactEvents"] = contacts;
  j["freeLapTime"] = s.free_lap_finished ? s.free_lap_time : 0.0;
  j["timeOverFreeLap"] = s.TimeOverFreeLap();
  if (s.free_lap_cached) j["freeLapCached"] = *s.free_lap_cached;
  j["scenario"] = s.scenario;
  j["strategy"] = s.strategy;
  j["controller"] = s.controller;
  j["lidar"] = s.lidar;
  j["preset"] = s.config;
  j["mpcModel"] = s.mpc_model;
  j["gripScale"] = s.grip_scale;
  j["nudge"] = s.nudge;
  j["perception"] = {{"latency", LatencyJson(s.perception_latency)},
                     {"latencyMode", s.latency_measured ? "measured" : "fixed"},
                     {"scans", s.perception_latency.samples},
                     {"laneSwitches", s.lane_switches},
                     {"blockedScans", s.blocked_scans}};
  j["control"] = {{"controller", s.controller},
                  {"solver", s.solver},
                  {"latency", LatencyJson(s.control_latency)},
                  {"meanQpIterations", s.mean_qp_iterations},
                  {"qpNotConverged", s.qp_not_converged},
                  {"lateralError", ErrorJson(s.lateral_error)},
                  {"headingError", ErrorJson(s.heading_error)}};
  const FaultCounts& in = s.faults_injected;
  const DegradedModeCounts& out = s.faults_handled;
  j["faults"] = {{"injected",
                  {{"pointsDropped", in.points_dropped},
                   {"scansLost", in.scans_lost},
                   {"scansDelayed", in.scans_delayed},
                   {"odometryJumps", in.odometry_jumps},
                   {"odometryLost", in.odometry_lost},
                   {"controllerNans", in.controller_nans}}},
                 {"handled",
                  {{"lateScansDropped", out.late_scans_dropped},
                   {"odometryRejected", out.odometry_rejected},
                   {"deadReckonedSteps", out.dead_reckoned_steps},
                   {"coastingSteps", out.coasting_steps},
                   {"nonfiniteCommands", out.nonfinite_commands}}}};
  j["racelineSolveTime"] = s.raceline_solve_time;
  j["simTime"] = s.sim_time;
  j["wallTime"] = s.wall_time;
  if (s.interrupted) j["interrupted"] = true;
  if (!s.files.empty()) {
    nlohmann::ordered_json files = nlohmann::ordered_json::object();
    for (const auto& [kind, path] : s.files) files[kind] = path;
    j["files"] = files;
  }
  return j;
}

RaceSummary RaceSummaryFromJson(const nlohmann::json& json) {
  const Reader r(json);
  RaceSummary s;
  s.score.time = r.Number("time");
  s.score.raw_time = r.Number("rawTime");
  s.score.contact_penalty = r.Number("contactPenalty");
  s.score.track_limit_penalty = r.Number("trackLimitPenalty");
  s.score.has_finished = r.Integer("hasFinished") != 0;
  s.score.contacts = r.Integer("contacts");
  if (r.Has("contactEvents")) {  // written since 2026-12-24
    for (const Reader& c : r.Objects("contactEvents")) {
      s.contact_events.push_back({c.Number("time"), c.String("car"), c.Number("x"), c.Number("y")});
    }
  }
  s.score.overtakes = r.Integer("overtakes");
  s.score.npcs = r.Integer("npcs");
  s.score.avg_speed = r.Number("avgSpeed");
  s.score.peak_speed = r.Number("peakSpeed");
  s.score.distance = r.Number("distance");
  s.free_lap_time = r.Number("freeLapTime");
  s.free_lap_finished = s.free_lap_time > 0.0;
  if (r.Has("freeLapCached")) s.free_lap_cached = r.Boolean("freeLapCached");
  s.scenario = r.String("scenario");
  s.strategy = r.String("strategy");
  s.controller = r.String("controller");
  s.lidar = r.String("lidar");
  s.config = r.String("preset");
  s.mpc_model = r.String("mpcModel");
  s.grip_scale = r.Number("gripScale");
  s.nudge = r.String("nudge");
  const Reader perception = r.Object("perception");
  s.perception_latency = LatencyOf(perception.Object("latency"));
  s.latency_measured = perception.String("latencyMode") == "measured";
  s.lane_switches = perception.Integer("laneSwitches");
  s.blocked_scans = perception.Integer("blockedScans");
  const Reader control = r.Object("control");
  s.solver = control.String("solver");
  s.control_latency = LatencyOf(control.Object("latency"));
  s.mean_qp_iterations = control.Number("meanQpIterations");
  s.qp_not_converged = control.Integer("qpNotConverged");
  if (control.Has("lateralError")) {  // written since issue 21
    const auto error = [&](const char* key) {
      const Reader e = control.Object(key);
      return ErrorStats{e.Number("mean"), e.Number("p95"), e.Number("max")};
    };
    s.lateral_error = error("lateralError");
    s.heading_error = error("headingError");
  }
  if (r.Has("faults")) {  // written since the faults came (issue 24)
    const Reader faults = r.Object("faults");
    const Reader in = faults.Object("injected");
    s.faults_injected = {in.Integer64("pointsDropped"), in.Integer("scansLost"),
                         in.Integer("scansDelayed"),    in.Integer("odometryJumps"),
                         in.Integer("odometryLost"),    in.Integer("controllerNans")};
    const Reader out = faults.Object("handled");
    s.faults_handled = {out.Integer("lateScansDropped"), out.Integer("odometryRejected"),
                        out.Integer("deadReckonedSteps"), out.Integer("coastingSteps"),
                        out.Integer("nonfiniteCommands")};
  }
  s.raceline_solve_time = r.Number("racelineSolveTime");
  s.sim_time = r.Number("simTime");
  s.wall_time = r.Number("wallTime");
  s.interrupted = r.Has("interrupted") && r.Boolean("interrupted");
  if (r.Has("files")) {
    for (const auto& [kind, path] : r.Object("files").json().items()) {
      if (!path.is_string())
        throw InputError("race summary: files." + kind + " has the wrong type");
      s.files.emplace_back(kind, path.get<std::string>());
    }
  }
  return s;
}

void PrintRaceSummary(const RaceSummary& s) {
  fmt::print("{}{}, config {} (strategy {}, {}, {} LiDAR){}\n", s.scenario,
             s.no_npcs ? " without NPCs" : "", s.config, s.strategy, s.controller, s.lidar,
             s.differences.empty() ? "" : "; differs from the paper stack in " + s.differences);
  PrintScoreTable(s.score);
  if (!s.contact_events.empty()) {
    std::string list;
    for (const ContactRecord& c : s.contact_events) {
      list += fmt::format("{}{} at {:.2f} s ({:.1f}, {:.1f})", list.empty() ? "" : "; ", c.car,
                          c.time, c.x, c.y);
    }
    fmt::print("contacts at  {}\n", list);
  }
  const bool cached = s.free_lap_cached.value_or(false);
  if (s.free_lap_finished) {
    fmt::print("free lap     {:.4f} s (the same car and stack alone{}); race / free lap = {:.4f}\n",
               s.free_lap_time, cached ? ", from the cache" : "", s.TimeOverFreeLap());
  } else {
    fmt::print("free lap     did not finish\n");
  }
  fmt::print(
      "perception   {} scans, latency mean {:.1f} ms, p99 {:.1f} ms ({}); {} lane switches, "
      "{} blocked scans\n",
      s.perception_latency.samples, 1e3 * s.perception_latency.mean, 1e3 * s.perception_latency.p99,
      s.latency_measured ? "measured" : "fixed", s.lane_switches, s.blocked_scans);
  // The step's compute: the trajectory publisher and the controller (`bench mpc` times the MPC
  // alone).
  fmt::print("control      {} steps, trajectory + {} compute mean {:.1f} us, p99 {:.1f} us{}\n",
             s.control_latency.samples, s.controller, 1e6 * s.control_latency.mean,
             1e6 * s.control_latency.p99,
             s.controller == "mpc" ? fmt::format(", {:.1f} QP iterations, {} not converged",
                                                 s.mean_qp_iterations, s.qp_not_converged)
                                   : "");
  fmt::print(
      "tracking     lateral error mean {:.2f} m, p95 {:.2f} m, max {:.2f} m; heading error p95 "
      "{:.1f} deg, max {:.1f} deg (the car against its published trajectory)\n",
      s.lateral_error.mean, s.lateral_error.p95, s.lateral_error.max,
      s.heading_error.p95 * 180.0 / 3.14159265358979323846,
      s.heading_error.max * 180.0 / 3.14159265358979323846);
  const FaultCounts& in = s.faults_injected;
  const DegradedModeCounts& out = s.faults_handled;
  if (in.points_dropped + in.scans_lost + in.scans_delayed + in.odometry_jumps + in.odometry_lost +
          in.controller_nans + out.late_scans_dropped + out.odometry_rejected +
          out.dead_reckoned_steps + out.coasting_steps + out.nonfinite_commands >
      0) {
    fmt::print(
        "faults       injected: {} points dropped, {} scans lost, {} delayed, {} odometry jumps, "
        "{} odometry messages lost, {} NaN controller outputs\n"
        "             handled: {} late scans dropped, {} odometry rejected, {} steps "
        "dead-reckoned, {} coasting, {} non-finite commands replaced\n",
        in.points_dropped, in.scans_lost, in.scans_delayed, in.odometry_jumps, in.odometry_lost,
        in.controller_nans, out.late_scans_dropped, out.odometry_rejected, out.dead_reckoned_steps,
        out.coasting_steps, out.nonfinite_commands);
  }
  fmt::print("wall         {:.2f} s for {:.1f} s simulated ({})\n", s.wall_time,
             s.sim_time + s.free_lap_sim_time,
             s.no_npcs ? "the free lap"
             : cached  ? "the race; the free lap from the cache"
                       : "race and free lap");
}

}  // namespace slipstream
