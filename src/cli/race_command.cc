// `slipstream race`: the paper's stack (LiDAR lane occupancy → lane selector → trajectory
// publisher → MPC) racing a scenario in the simulator, with the free lap of the same car and stack
// alone for comparison.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/commands.h"
#include "cli/race_recorder.h"
#include "cli/score_json.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "io/results_db.h"
#include "io/scenario_yaml.h"
#include "race/vehicle_limits.h"
#include "sim/lidar.h"
#include "sim/simulation.h"
#include "slipstream_version.h"
#include "stack/agent.h"

namespace slipstream::cli {
namespace {

// Set by SIGINT / SIGTERM while a race runs: the simulation stops at the next step and the logs are
// finalized (a second Ctrl-C kills as usual).
std::atomic<bool> g_stop_requested{false};

extern "C" void RequestStop(int signal) {
  g_stop_requested.store(true);
  std::signal(signal, SIG_DFL);
}

// The simulator's side of the boundary: messages in, one command out.
class StackDriver : public EgoDriver {
 public:
  explicit StackDriver(Agent& agent) : agent_(&agent) {}
  msgs::ControlCommand Drive(const msgs::Odometry& odometry) override {
    return agent_->OnOdometry(odometry);
  }
  void OnPointCloud(const msgs::PointCloud& cloud) override { agent_->OnPointCloud(cloud); }

 private:
  Agent* agent_;
};

struct Latency {
  double mean = 0.0, p99 = 0.0, max = 0.0;
  int samples = 0;
};

Latency Summarize(std::vector<double> values) {
  Latency l;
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

struct RaceRun {
  SimulationResult result;
  Latency perception, control;
  int switches = 0;
  int blocked_scans = 0;
  int qp_not_converged = 0;
  double mean_qp_iterations = 0.0;
  double wall = 0.0;
};

struct RaceState {
  std::string preset = "paper";
  std::string scenario = "aichallenge2021-train";
  std::string strategy = "paper";
  std::string controller = "mpc";
  std::string lidar = "competition";
  std::string latency = "0.02";
  std::string solver = "constrained";
  std::string weights = "paper";
  std::string mpc_model = "kinematic";
  std::string nudge = "off";
  double nudge_clearance = LateralNudgeParams{}.clearance;
  int pause_scans = 10;
  double optimized_gate = 25.0;
  double speed_scale = 1.0;
  double grip_scale = 0.8;
  bool no_npcs = false;
  std::string free_lap_cache;
  bool json = false;
  bool check = false;
  std::string trace;
  std::string out_dir;
  std::string log;
  std::string report;
  std::string log_compression = "zstd";
};

// What differs from the paper's stack, for the result's title line.
std::string StackNote(const RaceState& state) {
  const RaceState paper;
  std::string note;
  if (state.mpc_model != paper.mpc_model) note += fmt::format(", {} model", state.mpc_model);
  if (state.grip_scale != paper.grip_scale)
    note += fmt::format(", grip scale {}", state.grip_scale);
  if (state.nudge != paper.nudge) note += fmt::format(", nudge {}", state.nudge);
  return note;
}

// --out DIR fills in the paths not given one by one; --trace is the ego CSV.
RaceLogPaths LogPaths(const RaceState& state) {
  RaceLogPaths paths;
  paths.compression = ParseMcapCompression(state.log_compression, "--log-compression");
  paths.mcap = state.log;
  paths.report = state.report;
  paths.ego_csv = state.trace;
  if (!state.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(state.out_dir, ec);
    if (ec || !std::filesystem::is_directory(state.out_dir)) {
      throw InputError(fmt::format("--out {}: cannot create the directory: {}", state.out_dir,
                                   ec ? ec.message() : "not a directory"));
    }
    const std::filesystem::path dir(state.out_dir);
    if (paths.mcap.empty()) paths.mcap = (dir / "race.mcap").string();
    if (paths.report.empty()) paths.report = (dir / "report.html").string();
    if (paths.ego_csv.empty()) paths.ego_csv = (dir / "ego.csv").string();
    paths.scans_csv = (dir / "scans.csv").string();
  }
  for (const auto& [option, path, extension] :
       {std::tuple{"--log", paths.mcap, ".mcap"}, std::tuple{"--report", paths.report, ".html"}}) {
    if (!path.empty() && std::filesystem::path(path).extension() != extension) {
      throw InputError(fmt::format("{} {}: expected a {} file", option, path, extension));
    }
  }
  return paths;
}

RaceRun RunOnce(const LoadedScenario& loaded, const Scenario& scenario, const RaceLines& lanes,
                const StackParams& params, const std::string& lidar_preset,
                RaceRecorder* recorder) {
  Agent agent(loaded.track, lanes, params);
  agent.set_observer(recorder);
  StackDriver driver(agent);
  LidarSimulator lidar(loaded.track, LidarPreset(lidar_preset));
  RunOptions options;
  options.lidar = &lidar;
  options.stop_requested = [] { return g_stop_requested.load(std::memory_order_relaxed); };
  if (recorder != nullptr) options.observer = [recorder](const World& w) { recorder->OnStep(w); };
  RaceRun run;
  const auto t0 = std::chrono::steady_clock::now();
  run.result = RunRace(loaded.track, scenario, driver, options);
  run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<double> perception, control;
  EgoLane last = EgoLane::kOuter;
  for (const ScanRecord& s : agent.scans()) {
    perception.push_back(params.perception_latency >= 0.0 ? params.perception_latency
                                                          : s.compute_time);
    run.switches += s.selected != last ? 1 : 0;
    run.blocked_scans += s.reason == LaneDecisionReason::kBlocked ? 1 : 0;
    last = s.selected;
  }
  double iterations = 0.0;
  for (const ControlRecord& c : agent.controls()) {
    control.push_back(c.compute_time);
    iterations += c.qp_iterations;
    run.qp_not_converged += c.qp_converged ? 0 : 1;
  }
  run.mean_qp_iterations =
      agent.controls().empty() ? 0.0 : iterations / static_cast<double>(agent.controls().size());
  run.perception = Summarize(perception);
  run.control = Summarize(control);
  return run;
}

// The free lap (the same car and stack alone from the same start) depends on the track, the ego's
// start, the car, the simulation settings, the stack's options and this build, not on the NPCs:
// races that share those — a sweep's generated scenarios all do — can share one. The key hashes
// all of them: the scenario as written without its name and NPCs, the content of each file it
// names (built-in data is part of the build), the race options and the version. The seed only
// where it can matter: it draws the odometry noise and the LiDAR's range noise and dropout.
std::string FreeLapKey(const LoadedScenario& loaded, const RaceState& state) {
  ScenarioSpec spec = loaded.spec;
  spec.name.clear();
  spec.npcs.clear();
  const LidarConfig lidar = LidarPreset(state.lidar);
  const OdometryNoise& noise = spec.odometry_noise;
  const bool noisy = noise.position > 0.0 || noise.yaw > 0.0 || noise.speed > 0.0 ||
                     lidar.range_noise > 0.0 || lidar.dropout > 0.0;
  if (!noisy) spec.seed = 0;
  // The version names the commit, and with uncommitted changes only "-dirty", not which: the
  // executable's size and modification time stand for the build itself.
  std::string text = std::string(SLIPSTREAM_VERSION) + "\n";
  try {
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe");
    text += fmt::format("{} {} {}\n", exe.string(), std::filesystem::file_size(exe),
                        std::filesystem::last_write_time(exe).time_since_epoch().count());
  } catch (const std::filesystem::filesystem_error& e) {
    throw InputError(fmt::format("--free-lap-cache: cannot identify this build: {}", e.what()));
  }
  text += FormatScenarioYaml(spec) + "\n";
  const auto builtin = BuiltinScenarioNames();
  if (std::find(builtin.begin(), builtin.end(), state.scenario) == builtin.end()) {
    const std::filesystem::path dir = std::filesystem::path(state.scenario).parent_path();
    for (const std::string& ref : {spec.map, spec.track, spec.vehicle}) {
      if (ref.empty() || ref.starts_with("builtin:")) continue;
      const std::filesystem::path path =
          std::filesystem::path(ref).is_absolute() ? std::filesystem::path(ref) : dir / ref;
      text += ref + " " + StableHash(ReadTextFile(path.string())) + "\n";
    }
  }
  text += fmt::format(
      "strategy={} controller={} solver={} weights={} model={} lidar={} latency={} pause_scans={} "
      "optimized_gate={:.17g} speed_scale={:.17g} grip_scale={:.17g} nudge={} "
      "nudge_clearance={:.17g}\n",
      state.strategy, state.controller, state.solver, state.weights, state.mpc_model, state.lidar,
      state.latency, state.pause_scans, state.optimized_gate, state.speed_scale, state.grip_scale,
      state.nudge, state.nudge_clearance);
  return StableHash(text);
}

// A cache entry: {"key", "version", "freeLapTime", "hasFinished", "simTime"}. Read strictly: a file
// that is not one is an error naming it, not a silent re-run.
std::optional<RaceRun> ReadFreeLap(const std::filesystem::path& path, const std::string& key) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  const std::string text = ReadTextFile(path.string());
  const auto fail = [&](const std::string& why) {
    return InputError(
        fmt::format("{}: not a free-lap cache entry ({}); delete it", path.string(), why));
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw fail("not JSON");
  }
  if (!j.is_object() || !j.contains("key") || !j["key"].is_string() || j["key"] != key) {
    throw fail("its key does not match its name");
  }
  for (const char* field : {"freeLapTime", "simTime"}) {
    if (!j.contains(field) || !j[field].is_number() || !std::isfinite(j[field].get<double>()) ||
        j[field].get<double>() < 0.0) {
      throw fail(fmt::format("{} must be a number >= 0", field));
    }
  }
  if (!j.contains("hasFinished") || !j["hasFinished"].is_boolean()) {
    throw fail("hasFinished must be true or false");
  }
  RaceRun run;
  run.result.score.time = j["freeLapTime"].get<double>();
  run.result.score.has_finished = j["hasFinished"].get<bool>();
  run.result.sim_time = j["simTime"].get<double>();
  return run;
}

// Written to a temporary file and renamed: parallel races of a sweep may write the same entry, and
// a reader never sees half of one.
void WriteFreeLap(const std::filesystem::path& path, const std::string& key, const RaceRun& run) {
  const nlohmann::ordered_json j = {{"key", key},
                                    {"version", SLIPSTREAM_VERSION},
                                    {"freeLapTime", run.result.score.time},
                                    {"hasFinished", run.result.score.has_finished},
                                    {"simTime", run.result.sim_time}};
  const std::filesystem::path tmp =
      path.string() + fmt::format(".tmp{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    if (!out)
      throw InputError(fmt::format("{}: cannot write the free-lap cache entry", tmp.string()));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    throw InputError(
        fmt::format("{}: cannot write the free-lap cache entry: {}", path.string(), ec.message()));
  }
}

nlohmann::ordered_json LatencyJson(const Latency& l) {
  return {{"mean", l.mean}, {"p99", l.p99}, {"max", l.max}, {"samples", l.samples}};
}

int Run(const RaceState& state) {
  const LoadedScenario loaded = LoadScenario(state.scenario);
  StackParams params;
  params.controller =
      state.controller == "mpc" ? ControllerKind::kMpc : ControllerKind::kPurePursuit;
  params.mpc.solver =
      state.solver == "constrained" ? MpcSolver::kConstrained : MpcSolver::kUnconstrained;
  params.mpc.weights = state.weights == "paper" ? PaperWeights() : BaselineWeights();
  const VehicleParams& vehicle = loaded.scenario.vehicle;
  ApplyVehicle(vehicle, params.mpc);
  params.mpc.vehicle_model =
      state.mpc_model == "dynamic" ? MpcModel::kDynamic : MpcModel::kKinematic;
  params.pure_pursuit.wheelbase = vehicle.Wheelbase();
  params.pure_pursuit.max_steering = vehicle.max_steering_angle;
  params.planner.nudge.enabled = state.nudge == "on";
  params.planner.nudge.clearance = state.nudge_clearance;
  params.planner.selector.pause_scans = state.pause_scans;
  params.planner.selector.optimized_gate = state.optimized_gate;
  params.planner.selector.use_optimized = state.strategy == "paper";
  RaceLinesParams lines_params;
  lines_params.speed_scale = state.speed_scale;
  lines_params.grip_scale = state.grip_scale;
  if (std::string error = Validate(lines_params); !error.empty()) throw InputError(error);
  if (state.latency == "measured") {
    params.perception_latency = -1.0;
  } else {
    try {
      std::size_t used = 0;
      params.perception_latency = std::stod(state.latency, &used);
      if (used != state.latency.size() || params.perception_latency < 0.0) throw std::exception();
    } catch (const std::exception&) {
      throw InputError(fmt::format("--perception-latency '{}': expected seconds >= 0 or 'measured'",
                                   state.latency));
    }
  }
  if (std::string error = Validate(params); !error.empty()) throw InputError(error);

  const RaceLogPaths paths = LogPaths(state);
  if (state.check) {
    fmt::print("ok: {} with the {} stack ({}, {} LiDAR{})\n", loaded.scenario.name, state.strategy,
               state.controller, state.lidar, StackNote(state));
    return 0;
  }

  const RaceLines lanes =
      BuildRaceLines(loaded.track, SpeedProfileParamsOf(vehicle), vehicle.width, lines_params);
  Scenario alone = loaded.scenario;
  alone.npcs.clear();
  // The logs record the race (or the free lap with --no-npcs); opening them first makes a bad
  // path fail before minutes of racing.
  const Scenario& logged = state.no_npcs ? alone : loaded.scenario;
  std::unique_ptr<RaceRecorder> recorder;
  if (paths.Any()) recorder = std::make_unique<RaceRecorder>(loaded.track, logged, lanes, paths);
  g_stop_requested.store(false);
  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  // The cache holds repeatable free laps only: not with --no-npcs (the free lap is the run, with
  // its logs) and not with a measured perception latency.
  const bool cacheable =
      !state.free_lap_cache.empty() && !state.no_npcs && state.latency != "measured";
  std::filesystem::path cache_path;
  std::string cache_key;
  std::optional<RaceRun> cached;
  if (cacheable) {
    std::error_code ec;
    std::filesystem::create_directories(state.free_lap_cache, ec);
    if (ec || !std::filesystem::is_directory(state.free_lap_cache)) {
      throw InputError(fmt::format("--free-lap-cache {}: cannot create the directory: {}",
                                   state.free_lap_cache, ec ? ec.message() : "not a directory"));
    }
    cache_key = FreeLapKey(loaded, state);
    cache_path = std::filesystem::path(state.free_lap_cache) / (cache_key + ".json");
    cached = ReadFreeLap(cache_path, cache_key);
  }
  const RaceRun free_lap = cached ? *cached
                                  : RunOnce(loaded, alone, lanes, params, state.lidar,
                                            state.no_npcs ? recorder.get() : nullptr);
  if (cacheable && !cached && !free_lap.result.interrupted) {
    WriteFreeLap(cache_path, cache_key, free_lap);
  }
  const RaceRun race =
      state.no_npcs || free_lap.result.interrupted
          ? free_lap
          : RunOnce(loaded, loaded.scenario, lanes, params, state.lidar, recorder.get());
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const bool interrupted = race.result.interrupted;
  const RaceScore& score = race.result.score;
  const double free_time = free_lap.result.score.time;

  nlohmann::ordered_json j = ScoreJson(score);
  j["freeLapTime"] = free_lap.result.score.has_finished ? free_time : 0.0;
  j["timeOverFreeLap"] = free_lap.result.score.has_finished ? score.time / free_time : 0.0;
  if (cacheable) j["freeLapCached"] = cached.has_value();
  j["scenario"] = loaded.scenario.name;
  j["strategy"] = state.strategy;
  j["controller"] = state.controller;
  j["lidar"] = state.lidar;
  j["preset"] = state.preset;
  j["mpcModel"] = state.mpc_model;
  j["gripScale"] = state.grip_scale;
  j["nudge"] = state.nudge;
  j["perception"] = {{"latency", LatencyJson(race.perception)},
                     {"latencyMode", state.latency == "measured" ? "measured" : "fixed"},
                     {"scans", race.perception.samples},
                     {"laneSwitches", race.switches},
                     {"blockedScans", race.blocked_scans}};
  j["control"] = {{"controller", state.controller},
                  {"solver", state.controller == "mpc" ? state.solver : "none"},
                  {"latency", LatencyJson(race.control)},
                  {"meanQpIterations", race.mean_qp_iterations},
                  {"qpNotConverged", race.qp_not_converged}};
  j["racelineSolveTime"] = lanes.raceline_solve_time;
  j["simTime"] = race.result.sim_time;
  j["wallTime"] = race.wall + (state.no_npcs ? 0.0 : free_lap.wall);
  if (interrupted) j["interrupted"] = true;
  if (recorder) {
    const nlohmann::ordered_json meta = {
        {"scenario", loaded.scenario.name},
        {"strategy", state.strategy},
        {"controller", state.controller},
        {"lidar", state.lidar},
        {"latency", state.latency == "measured" ? std::string("measured") : state.latency + " s"},
        {"npcs", !state.no_npcs}};
    recorder->Finish(race.result, meta, j);
    nlohmann::ordered_json files = nlohmann::ordered_json::object();
    for (const auto& [kind, path, bytes] : recorder->written()) files[kind] = path;
    j["files"] = files;
  }
  if (interrupted) {
    std::cerr << fmt::format("slipstream race: interrupted at t = {:.1f} s{}\n",
                             race.result.sim_time,
                             recorder ? "; the logs are complete up to there" : "");
  }
  if (state.json) {
    std::cout << j.dump(2) << "\n";
    return interrupted ? 130 : 0;
  }
  fmt::print("{} with the {} stack ({}, {} LiDAR{}){}\n", loaded.scenario.name, state.strategy,
             state.controller, state.lidar, StackNote(state), state.no_npcs ? ", no NPCs" : "");
  PrintScoreTable(score);
  if (free_lap.result.score.has_finished) {
    fmt::print("free lap     {:.4f} s (the same car and stack alone{}); race / free lap = {:.4f}\n",
               free_time, cached ? ", from the cache" : "", score.time / free_time);
  } else {
    fmt::print("free lap     did not finish\n");
  }
  fmt::print(
      "perception   {} scans, latency mean {:.1f} ms, p99 {:.1f} ms ({}); {} lane switches, "
      "{} blocked scans\n",
      race.perception.samples, 1e3 * race.perception.mean, 1e3 * race.perception.p99,
      state.latency == "measured" ? "measured" : "fixed", race.switches, race.blocked_scans);
  // The step's compute: the trajectory publisher and the controller (`bench mpc` times the MPC
  // alone).
  fmt::print("control      {} steps, trajectory + {} compute mean {:.1f} us, p99 {:.1f} us{}\n",
             race.control.samples, state.controller, 1e6 * race.control.mean,
             1e6 * race.control.p99,
             state.controller == "mpc" ? fmt::format(", {:.1f} QP iterations, {} not converged",
                                                     race.mean_qp_iterations, race.qp_not_converged)
                                       : "");
  fmt::print("wall         {:.2f} s for {:.1f} s simulated ({})\n", j["wallTime"].get<double>(),
             race.result.sim_time + (state.no_npcs || cached ? 0.0 : free_lap.result.sim_time),
             state.no_npcs ? "the free lap"
             : cached      ? "the race; the free lap from the cache"
                           : "race and free lap");
  if (recorder) {
    for (const auto& [kind, path, bytes] : recorder->written()) {
      fmt::print("{:<12} {} ({:.1f} MB)\n", kind, path, 1e-6 * static_cast<double>(bytes));
    }
  }
  return interrupted ? 130 : 0;
}

// --preset slipstream: the options of this project's stack where they were not given.
void ApplyPreset(RaceState& state, const CLI::App& cmd) {
  if (state.preset != "slipstream") return;
  if (cmd.count("--mpc-model") == 0) state.mpc_model = "dynamic";
  if (cmd.count("--grip-scale") == 0) state.grip_scale = 0.9;
  if (cmd.count("--nudge") == 0) state.nudge = "on";
}

}  // namespace

Command AddRaceCommand(CLI::App& app) {
  auto state = std::make_shared<RaceState>();
  CLI::App* cmd = app.add_subcommand(
      "race",
      "Race a scenario with the full stack: LiDAR → ray-ground filter, crop box, lane occupancy → "
      "lane-switch state machine → trajectory publisher → MPC; also runs the free lap (the same "
      "car and stack alone) and prints both");
  cmd->add_option("--preset", state->preset,
                  "paper (default): the paper's stack — kinematic MPC, grip scale 0.8, no nudge; "
                  "slipstream: this project's — the dynamic MPC, grip scale 0.9, the lateral "
                  "nudge (options given as well override the preset's)")
      ->check(CLI::IsMember({"paper", "slipstream"}));
  cmd->add_option("--scenario", state->scenario,
                  "built-in scenario name or a scenario YAML file (default aichallenge2021-train)");
  cmd->add_option("--strategy", state->strategy,
                  "paper: the three lanes and the optimized line (default); lanes: the three "
                  "lanes only")
      ->check(CLI::IsMember({"paper", "lanes"}));
  cmd->add_option("--controller", state->controller, "mpc (default) or pure-pursuit")
      ->check(CLI::IsMember({"mpc", "pure-pursuit"}));
  cmd->add_option("--mpc-solver", state->solver,
                  "constrained (box on a, steering, steering rate, speed; ADMM; default) or "
                  "unconstrained (Cholesky, clipped)")
      ->check(CLI::IsMember({"constrained", "unconstrained"}));
  cmd->add_option("--mpc-weights", state->weights,
                  "paper (position, heading -25 %, speed x20; default) or baseline")
      ->check(CLI::IsMember({"paper", "baseline"}));
  cmd->add_option("--mpc-model", state->mpc_model,
                  "kinematic (default; Autoware.Auto's) or dynamic (linear-tire bicycle with side "
                  "slip and yaw rate, from 10 m/s)")
      ->check(CLI::IsMember({"kinematic", "dynamic"}));
  cmd->add_option(
         "--nudge", state->nudge,
         "off (default): the paper's lanes as they are; on: shift the path up to 2 m sideways, "
         "within the track, away from a car that reaches into the lane")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--nudge-clearance", state->nudge_clearance,
                  "metres from the ego's centre line the nudge keeps to any point of another car "
                  "(default 2: half the car's width and a metre)")
      ->check(CLI::Range(0.5, 5.0));
  cmd->add_option("--lidar", state->lidar, "LiDAR preset (default competition)")
      ->check(CLI::IsMember(LidarPresetNames()));
  cmd->add_option("--perception-latency", state->latency,
                  "seconds from a scan to the planner (default 0.02, the paper's lane occupancy; "
                  "0.7 replays its clustering), or 'measured' (compute time; not repeatable)");
  cmd->add_option("--pause-scans", state->pause_scans,
                  "scans without a second switch after a switch (default 10, the winning code; "
                  "the paper's 10 s is 100)")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--optimized-gate", state->optimized_gate,
                  "seconds from the start before the optimized line may be used (default 25)")
      ->check(CLI::Range(0.0, 300.0));
  cmd->add_option("--grip-scale", state->grip_scale,
                  "plan each line's speed profile with the tires' friction times this (default "
                  "0.8: the point-mass profile overestimates the simulated car's cornering)")
      ->check(CLI::Range(0.3, 1.5));
  cmd->add_option("--speed-scale", state->speed_scale,
                  "planned speed = this x each line's speed profile (default 1)")
      ->check(CLI::Range(0.3, 1.2));
  cmd->add_flag("--no-npcs", state->no_npcs, "the free lap alone");
  cmd->add_option("--free-lap-cache", state->free_lap_cache,
                  "directory of free laps already run (created): the free lap is read from it when "
                  "this track, start, car, options and build have one, else run and stored (sweep "
                  "uses <db>.free-laps); not used with --no-npcs or a measured latency");
  cmd->add_option("--out", state->out_dir,
                  "write everything into this directory (created): race.mcap, report.html, "
                  "ego.csv, scans.csv");
  cmd->add_option("--log", state->log,
                  "MCAP log of the race (ROS 2 topics, CDR; opens in Foxglove and `ros2 bag`)");
  cmd->add_option("--log-compression", state->log_compression,
                  "chunk compression of the MCAP log: zstd (default), lz4 or none");
  cmd->add_option("--report", state->report,
                  "self-contained HTML report: replay, plots, score (opens offline)");
  cmd->add_option("--trace", state->trace,
                  "the ego per odometry tick as CSV: t,x,y,yaw,vx,vy,yaw_rate,steering,s,d,lane,"
                  "cmd_steering,cmd_accel,planned_speed,lateral_error (base_link, map frame, SI)");
  cmd->add_flag("--check", state->check,
                "check the options and the scenario, print 'ok' and race nothing (sweep uses it "
                "to reject a bad parameter set before its first race)");
  cmd->add_flag("--json", state->json,
                "print JSON: the score keys of `sim`, freeLapTime, timeOverFreeLap, perception "
                "and control objects");
  return {cmd, [state, cmd]() {
            ApplyPreset(*state, *cmd);
            return Run(*state);
          }};
}

}  // namespace slipstream::cli
