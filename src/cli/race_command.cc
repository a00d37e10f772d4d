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
#include "common/input_error.h"
#include "dds/ros2_driver.h"
#include "dds/ros_participant.h"
#include "io/ros2_names.h"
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
  bool ros2 = false;
  std::string driver = "stack";
  dds::DriverOptions driver_options;
  double realtime = 0.0;
  double ros2_wait = 0.0;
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
  const bool ros2_driver = state.driver == "ros2";
  if (!state.ros2 && !ros2_driver &&
      (cmd.count("--realtime") > 0 || cmd.count("--ros2-wait") > 0)) {
    throw InputError("--realtime and --ros2-wait: only with --ros2 or --driver ros2");
  }
  for (const char* option :
       {"--command-topic", "--odometry-topic", "--points-topic", "--ros2-timeout"}) {
    if (!ros2_driver && cmd.count(option) > 0) {
      throw InputError(fmt::format("{}: only with --driver ros2", option));
    }
  }
  if (ros2_driver) {
    const dds::DriverTopics& t = state.driver_options.topics;
    ros2::DdsTopicName(t.command, "--command-topic");
    ros2::DdsTopicName(t.odometry, "--odometry-topic");
    ros2::DdsTopicName(t.points, "--points-topic");
  }
  std::unique_ptr<dds::RosParticipant> participant;
  std::unique_ptr<dds::DdsSink> live;
  std::unique_ptr<dds::Ros2Driver> driver;
  if (state.ros2 || ros2_driver) {
    participant = std::make_unique<dds::RosParticipant>(
        dds::ParticipantOptions{dds::DomainIdFromEnvironment(), "slipstream_race"});
  }
  if (state.ros2) {
    live = std::make_unique<dds::DdsSink>(*participant, state.realtime, !ros2_driver);
    state.options.live = live.get();
  }
  if (ros2_driver) {
    state.driver_options.realtime = state.realtime;
    driver = std::make_unique<dds::Ros2Driver>(*participant, state.driver_options);
    state.options.driver = driver.get();
  }
  if (state.check) {
    fmt::print("ok: {} with the {} config\n", loaded.scenario.name, config.name);
    return 0;
  }
  g_stop_requested.store(false);
  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  state.options.stop_requested = [d = driver.get()] {
    return g_stop_requested.load(std::memory_order_relaxed) || (d != nullptr && d->failed());
  };
  if (driver) {
    const double wait = cmd.count("--ros2-wait") > 0 ? state.ros2_wait : 30.0;
    std::cerr << fmt::format(
        "slipstream race: waiting up to {:g} s for a stack on domain {} "
        "({} -> {}, {})\n",
        wait, participant->domain_id(), state.driver_options.topics.odometry,
        state.driver_options.topics.command, state.driver_options.topics.points);
    if (!driver->WaitForStack(wait)) {
      std::cerr << "slipstream race: " << driver->error() << "\n";
      return 1;
    }
  } else if (live && state.ros2_wait > 0.0) {
    std::cerr << fmt::format(
        "slipstream race: waiting up to {:g} s for a ROS 2 subscriber "
        "(domain {})\n",
        state.ros2_wait, participant->domain_id());
    if (!live->WaitForSubscriber(state.ros2_wait)) {
      std::cerr << "slipstream race: no subscriber came; racing anyway\n";
    }
  }
  const RaceSummary summary = RunRaceWithFreeLap(loaded, config, state.options);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (driver) {
    const RaceScore& r = summary.score;
    driver->PublishScore(
        {r.time, r.raw_time, r.contact_penalty, r.track_limit_penalty, r.has_finished, r.contacts,
         r.overtakes, r.npcs, r.avg_speed, r.peak_speed, r.distance},
        summary.sim_time);
  }
  if (participant) participant->Flush(2.0);  // the score and last samples reach the readers
  if (driver && driver->failed()) {
    std::cerr << fmt::format("slipstream race: {} (the race stopped at t = {:.2f} s{})\n",
                             driver->error(), summary.sim_time,
                             summary.files.empty() ? "" : "; the logs are complete up to there");
    return 1;
  }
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
                      "(this project's: the dynamic MPC, grip scale 0.9, the lateral nudge); the "
                      "same as --config builtin:NAME")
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
  cmd->add_flag("--ros2", state->ros2,
                "publish the race live on ROS 2 topics over DDS as the MCAP log records them "
                "(domain ROS_DOMAIN_ID; topics, types and QoS in docs/ros2.md), and /clock");
  cmd->add_option("--driver", state->driver,
                  "what drives the race: stack (default: this stack, in process) or ros2 (a "
                  "ROS 2 stack on DDS: it gets odometry and LiDAR, sends "
                  "AckermannControlCommand; lockstep unless --realtime; docs/ros2.md); the free "
                  "lap beside the race stays this stack's")
      ->check(CLI::IsMember({"stack", "ros2"}));
  cmd->add_option("--command-topic", state->driver_options.topics.command,
                  "with --driver ros2: the AckermannControlCommand topic the car obeys (default "
                  "/control/command/control_cmd)");
  cmd->add_option("--odometry-topic", state->driver_options.topics.odometry,
                  "with --driver ros2: the nav_msgs/Odometry topic published (default "
                  "/localization/kinematic_state)");
  cmd->add_option("--points-topic", state->driver_options.topics.points,
                  "with --driver ros2: the LiDAR's PointCloud2 topic (default "
                  "/sensing/lidar/top/pointcloud_raw)");
  cmd->add_option("--ros2-timeout", state->driver_options.timeout,
                  "with --driver ros2 in lockstep: the longest wait for a command, after which "
                  "the race ends with an error (s, default 10)")
      ->check(CLI::Range(0.001, 3600.0))
      ->type_name("SECONDS");
  cmd->add_option("--realtime", state->realtime,
                  "with --ros2 or --driver ros2: pace the race at F x wall time (1: real time; "
                  "default 0: as fast as it runs, and lockstep with --driver ros2)")
      ->check(CLI::Range(0.0, 1000.0))
      ->type_name("F");
  cmd->add_option("--ros2-wait", state->ros2_wait,
                  "with --ros2: before racing, wait up to this long for a first subscriber; with "
                  "--driver ros2: for the stack (s, default 30)")
      ->check(CLI::Range(0.0, 600.0))
      ->type_name("SECONDS");
  cmd->add_flag("--print-config", state->print_config,
                "print the effective config (every key, YAML) and race nothing");
  cmd->add_flag("--check", state->check,
                "check the options, the config and the scenario, print 'ok' and race nothing");
  cmd->add_flag("--json", state->json, "print the result as JSON (docs/formats.md)");
  return {cmd, [state, cmd] { return Run(*state, *cmd); }};
}

}  // namespace slipstream::cli
