// `slipstream race`: the stack racing a scenario in the simulator, beside the free lap of the same
// car and stack alone. Options → a RaceConfig (race/config_loader.h) and RaceOptions; the race is
// race/race_runner.h's.
#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "cli/commands.h"
#include "cli/race_ros2.h"
#include "common/input_error.h"
#include "race/config_loader.h"
#include "race/config_shorthands.h"
#include "race/race_runner.h"

namespace slipstream::cli {
namespace {

// Set by SIGINT / SIGTERM while a race runs: the simulation stops at the next step and the logs
// are finalized (a second Ctrl-C kills as usual).
std::atomic<bool> g_stop_requested{false};

extern "C" void RequestStop(int signal) {
  g_stop_requested.store(true);
  std::signal(signal, SIG_DFL);
}

struct RaceState {
  std::string config;  // --config FILE or --preset NAME (builtin:NAME)
  std::string preset;
  std::vector<std::string> sets;
  std::vector<std::string> faults;                // --fault KIND=VALUE
  std::map<std::string, std::string> shorthands;  // option → value given
  RaceOptions options;
  std::string out_dir;
  bool print_config = false, check = false, json = false;
  RaceRos2Options ros2;
};

RaceConfig BuildConfig(const RaceState& state, const CLI::App& cmd) {
  RaceConfigBuilder builder;
  if (!state.preset.empty()) builder.ApplyFile("builtin:" + state.preset);
  if (!state.config.empty()) builder.ApplyFile(state.config);
  // Shorthands, then --set in the order given: the last word on a key wins.
  for (const ConfigShorthand& s : ConfigShorthands()) {
    if (cmd.count(std::string(s.option)) == 0) continue;
    const std::string& given = state.shorthands.at(std::string(s.option));
    builder.ApplyKey(std::string(s.path), s.to_yaml ? s.to_yaml(given) : given,
                     fmt::format("{} {}", s.option, given));
  }
  for (const std::string& fault : state.faults) {
    const std::string assignment = FaultAssignment(fault);
    const std::size_t eq = assignment.find('=');
    builder.ApplyKey(assignment.substr(0, eq), assignment.substr(eq + 1), "--fault " + fault);
  }
  for (const std::string& set : state.sets) builder.ApplyAssignment(set, "--set");
  return builder.Finish();
}

int Run(RaceState& state, const CLI::App& cmd) {
  const RaceConfig config = BuildConfig(state, cmd);
  if (state.print_config) {
    std::cout << FormatRaceConfig(config);
    return 0;
  }
  const LoadedScenario loaded = LoadScenario(state.options.scenario);
  state.options.logs.compression = config.logging.mcap_compression;
  state.options.logs = ResolveLogPaths(state.out_dir, state.options.logs);
  RaceRos2 ros2(state.ros2, cmd, state.options);
  if (state.check) {
    fmt::print("ok: {} with the {} config\n", loaded.scenario.name, config.name);
    return 0;
  }
  g_stop_requested.store(false);
  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  state.options.stop_requested = [d = ros2.driver()] {
    return g_stop_requested.load(std::memory_order_relaxed) || (d != nullptr && d->failed());
  };
  if (!ros2.WaitBeforeRace(cmd)) return 1;
  const RaceSummary summary = RunRaceWithFreeLap(loaded, config, state.options);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (const int failed = ros2.AfterRace(summary); failed != 0) return failed;
  if (summary.interrupted) {
    std::cerr << fmt::format("slipstream race: interrupted at t = {:.1f} s{}\n", summary.sim_time,
                             summary.files.empty() ? "" : "; the logs are complete up to there");
  }
  if (state.json) {
    std::cout << ToJson(summary).dump(2) << "\n";
  } else {
    PrintRaceSummary(summary);
    for (const auto& [kind, path] : summary.files) {
      std::error_code ec;
      const auto bytes = std::filesystem::file_size(path, ec);
      fmt::print("{:<12} {} ({:.1f} MB)\n", kind, path, ec ? 0.0 : 1e-6 * double(bytes));
    }
  }
  return summary.interrupted ? 130 : 0;
}

}  // namespace

Command AddRaceCommand(CLI::App& app) {
  auto state = std::make_shared<RaceState>();
  CLI::App* cmd = app.add_subcommand(
      "race",
      "Race a scenario with the full stack: LiDAR → ray-ground filter, crop box, lane occupancy → "
      "lane-switch state machine → trajectory publisher → MPC; also runs the free lap (the same "
      "car and stack alone) and prints both. What the stack is raced with is one config "
      "(docs/config.md): --preset or --config, then the shorthand options, then --set");
  cmd->add_option("--scenario", state->options.scenario,
                  "built-in scenario name or a scenario YAML file (default aichallenge2021-train)");
  auto* preset =
      cmd->add_option("--preset", state->preset,
                      "a shipped config: paper (the default: the paper's stack) or slipstream "
                      "(this project's: the predictive planner on tracked cars, the dynamic MPC, "
                      "profiles at 98 % of the car's envelope); the same as --config "
                      "builtin:NAME")
          ->check(CLI::IsMember(BuiltinConfigNames()));
  cmd->add_option("--config", state->config,
                  "a config file (YAML, read as a layer on the defaults; --print-config writes "
                  "one with every key) or builtin:NAME")
      ->excludes(preset);
  cmd->add_option("--set", state->sets,
                  "PATH=VALUE: one config key, e.g. --set planning.selector.pause_scans=20 (the "
                  "value is YAML; repeatable, applied after everything else)");
  for (const ConfigShorthand& s : ConfigShorthands()) {
    cmd->add_option(std::string(s.option), state->shorthands[std::string(s.option)],
                    fmt::format("{} (= --set {}=...)", s.help, s.path))
        ->type_name(std::string(s.value));
  }
  std::string kinds;
  for (const std::string_view k : FaultKinds())
    kinds += (kinds.empty() ? "" : ", ") + std::string(k);
  cmd->add_option("--fault", state->faults,
                  "KIND=VALUE: inject a fault into the race (= --set faults.KIND=VALUE with _ for "
                  "-; repeatable; seeded; the free lap runs without): " +
                      kinds + " (docs/faults.md)")
      ->type_name("KIND=VALUE");
  cmd->add_flag("--no-npcs", state->options.no_npcs, "the free lap alone");
  cmd->add_option("--cache", state->options.cache_dir,
                  "directory (created) of free laps and planner lines shared by races with the "
                  "same track, start, car, config and build (sweep uses DB.cache)");
  cmd->add_option("--out", state->out_dir,
                  "write everything into this directory (created): race.mcap, report.html, "
                  "ego.csv, scans.csv");
  cmd->add_option("--log", state->options.logs.mcap,
                  "MCAP log of the race (ROS 2 topics, CDR; opens in Foxglove and `ros2 bag`)");
  cmd->add_option("--report", state->options.logs.report,
                  "self-contained HTML report: replay, plots, score (opens offline)");
  cmd->add_option("--trace", state->options.logs.ego_csv,
                  "the ego per odometry tick as CSV (docs/formats.md)");
  AddRaceRos2Options(*cmd, state->ros2);
  cmd->add_flag("--print-config", state->print_config,
                "print the effective config (every key, YAML) and race nothing");
  cmd->add_flag("--check", state->check,
                "check the options, the config and the scenario, print 'ok' and race nothing");
  cmd->add_flag("--json", state->json, "print the result as JSON (docs/formats.md)");
  return {cmd, [state, cmd] { return Run(*state, *cmd); }};
}

}  // namespace slipstream::cli
