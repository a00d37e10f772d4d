#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "cli/commands.h"
#include "cli/number_validators.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "io/pcd.h"
#include "io/scenario_yaml.h"
#include "sim/centerline_driver.h"
#include "sim/lidar.h"
#include "sim/sensors.h"
#include "sim/simulation.h"

namespace slipstream::cli {
namespace {

struct LidarState {
  std::string scenario = "aichallenge2021-train";
  std::string preset = "competition";
  double time = 0.0;
  std::string out;
  bool binary = false;
};

int Run(const LidarState& state) {
  LoadedScenario loaded = LoadScenario(state.scenario);
  if (state.time > loaded.scenario.time_limit) {
    throw InputError(fmt::format("--time {} is past the scenario's time limit {}", state.time,
                                 loaded.scenario.time_limit));
  }
  // Drive the race (centerline test driver) up to the requested time, then scan once.
  loaded.scenario.time_limit = std::max(state.time, 1e-9);
  CenterlineDriver driver(loaded.track, {}, loaded.scenario.vehicle.Wheelbase());
  LidarSimulator lidar(loaded.track, LidarPreset(state.preset));
  LidarScan scan;
  double scan_time = 0.0;
  RunOptions options;
  options.on_end = [&](const World& world) {
    scan_time = world.Time();
    scan = lidar.Scan(world.Time(), EgoLidarPose(world, loaded.track),
                      NpcLidarCars(world, loaded.track), loaded.scenario.seed);
  };
  RunRace(loaded.track, loaded.scenario, driver, options);
  WriteTextFile(state.out, FormatPcd(scan.cloud, state.binary));
  int cars = 0;
  for (const auto& t : scan.truth) cars += t.kind == PointTruth::Kind::kCar;
  fmt::print(stderr, "wrote {}: {} points of {} rays ({} on cars) at t = {:.2f} s, {} PCD\n",
             state.out, scan.cloud.points.size(), scan.rays, cars, scan_time,
             state.binary ? "binary" : "ASCII");
  return 0;
}

}  // namespace

Command AddLidarCommand(CLI::App& app) {
  auto state = std::make_shared<LidarState>();
  CLI::App* cmd = app.add_subcommand(
      "lidar",
      "Write one simulated LiDAR scan of a scenario at a given time as a PCD file (PCL, "
      "CloudCompare), "
      "in the sensor frame, the race driven up to then by the centerline test driver");
  cmd->add_option("--scenario", state->scenario,
                  "built-in scenario name or scenario YAML (default aichallenge2021-train)");
  cmd->add_option("--time", state->time, "race time of the scan, s (default 0)")
      ->check(NonNegativeNumber());
  cmd->add_option("--lidar,--preset", state->preset,
                  "sensor: competition, vlp32 or os128 (default competition)")
      ->check(CLI::IsMember(LidarPresetNames()));
  cmd->add_option("--out", state->out, "output .pcd file")->required();
  cmd->add_flag("--binary", state->binary, "binary PCD (default ASCII)");
  return {cmd, [state]() { return Run(*state); }};
}

}  // namespace slipstream::cli
