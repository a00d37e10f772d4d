#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "common/text_file.h"
#include "io/scenario_yaml.h"
#include "race/score_json.h"
#include "sim/centerline_driver.h"
#include "sim/lidar.h"
#include "sim/simulation.h"

namespace slipstream::cli {
namespace {

struct SimState {
  std::string scenario = "aichallenge2021-train";
  std::string driver = "centerline";
  CenterlineDriverParams params;
  bool json = false;
  bool no_npcs = false;
  std::string trace;
  std::string lidar;
};

int Run(const SimState& state) {
  LoadedScenario loaded = LoadScenario(state.scenario);
  if (state.no_npcs) loaded.scenario.npcs.clear();
  CenterlineDriver driver(loaded.track, state.params, loaded.scenario.vehicle.Wheelbase());
  const auto start = std::chrono::steady_clock::now();
  std::string trace = "t,x,y,yaw,vx,vy,yaw_rate,steering,s,d,inside\n";
  long long step = 0;
  const auto every = static_cast<long long>(loaded.scenario.physics_rate / 10.0);
  const StepObserver observer = [&](const World& world) {
    if (step++ % every != 0) return;
    const VehicleState& e = world.Ego();
    const Vec2 base = world.EgoBaseLink();
    const FrenetPoint f = loaded.track.ToFrenet(base, world.EgoTrackS());
    trace +=
        fmt::format("{:.3f},{:.3f},{:.3f},{:.5f},{:.3f},{:.3f},{:.5f},{:.5f},{:.2f},{:.3f},{}\n",
                    world.Time(), base.x, base.y, e.yaw, e.vx, e.vy, e.yaw_rate, e.steering, f.s,
                    f.d, loaded.track.Contains(f) ? 1 : 0);
  };
  RunOptions options;
  if (!state.trace.empty()) options.observer = observer;
  std::unique_ptr<LidarSimulator> lidar;
  long long lidar_points = 0;
  if (!state.lidar.empty()) {
    lidar = std::make_unique<LidarSimulator>(loaded.track, LidarPreset(state.lidar));
    options.lidar = lidar.get();
    options.on_scan = [&](const LidarScan& scan, const World&) {
      lidar_points += static_cast<long long>(scan.cloud.points.size());
    };
  }
  const SimulationResult result = RunRace(loaded.track, loaded.scenario, driver, options);
  if (!state.trace.empty()) WriteTextFile(state.trace, trace);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::ordered_json j = ScoreJson(result.score);
  j["simTime"] = result.sim_time;
  j["wallTime"] = wall;
  j["realTimeFactor"] = wall > 0.0 ? result.sim_time / wall : 0.0;
  if (lidar) {
    j["lidar"] = {{"preset", state.lidar},
                  {"scans", result.scans},
                  {"pointsPerScan",
                   result.scans > 0 ? static_cast<double>(lidar_points) / result.scans : 0.0},
                  {"secondsPerScan", result.scans > 0 ? result.lidar_seconds / result.scans : 0.0}};
  }
  j["scenario"] = loaded.scenario.name;
  j["driver"] = state.driver;
  if (state.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  PrintScoreTable(result.score);
  fmt::print("simulated    {:.1f} s in {:.3f} s wall ({:.0f}x real time)\n", result.sim_time, wall,
             j["realTimeFactor"].get<double>());
  if (lidar) {
    fmt::print("lidar        {}: {} scans, {:.0f} points and {:.3f} ms per scan\n", state.lidar,
               result.scans, j["lidar"]["pointsPerScan"].get<double>(),
               1e3 * j["lidar"]["secondsPerScan"].get<double>());
  }
  return 0;
}

}  // namespace

Command AddSimCommand(CLI::App& app) {
  auto state = std::make_shared<SimState>();
  CLI::App* cmd = app.add_subcommand("sim",
                                     "Run a scenario in the simulator with a simple built-in ego "
                                     "driver (no stack, no LiDAR) and print "
                                     "the score; for testing the world");
  cmd->add_option(
      "--scenario", state->scenario,
      "built-in scenario name (aichallenge2021-train, blind-zone) or a scenario YAML file (default "
      "aichallenge2021-train)");
  cmd->add_option("--driver", state->driver,
                  "ego driver: centerline (pure pursuit on a constant offset)")
      ->check(CLI::IsMember({"centerline"}));
  cmd->add_option("--speed", state->params.max_speed, "driver's speed cap, m/s (default 45)")
      ->check(CLI::Range(1.0, 150.0));
  cmd->add_option("--offset", state->params.offset,
                  "lateral offset from the centerline to drive at, m, > 0 left (default 0)");
  cmd->add_option("--lateral-accel", state->params.lateral_accel,
                  "driver's cornering limit, m/s^2 (default 7)")
      ->check(CLI::Range(0.5, 50.0));
  cmd->add_flag("--no-npcs", state->no_npcs, "run the scenario without its NPCs (a free lap)");
  cmd->add_option(
         "--lidar", state->lidar,
         "run with a simulated LiDAR: competition (the race's 16 x 360 sensor), vlp32 or os128; "
         "prints scans, points and ray-casting time per scan")
      ->check(CLI::IsMember(LidarPresetNames()));
  cmd->add_option(
      "--trace", state->trace,
      "write the ego's state every 0.1 s to this CSV: t,x,y,yaw,vx,vy,yaw_rate,steering,s,d,inside "
      "(base_link, map frame, SI)");
  cmd->add_flag(
      "--json", state->json,
      "print JSON: time, rawTime, contactPenalty, trackLimitPenalty, hasFinished, contacts, "
      "overtakes, avgSpeed, peakSpeed, simTime, wallTime, realTimeFactor");
  return {cmd, [state]() { return Run(*state); }};
}

}  // namespace slipstream::cli
