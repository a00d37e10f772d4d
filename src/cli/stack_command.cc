// `slipstream stack --ros2`: this project's stack as a ROS 2 node — LiDAR and odometry in,
// AckermannControlCommand out — against `race --driver ros2` or another simulator that speaks
// ROS 2 (docs/ros2.md). The node only wires DDS to the Agent (stack/agent.h).
#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "common/input_error.h"
#include "dds/ros2_driver.h"
#include "dds/ros_participant.h"
#include "io/cdr_reader.h"
#include "io/ros2_decode.h"
#include "io/ros2_messages.h"
#include "io/ros2_names.h"
#include "io/scenario_yaml.h"
#include "race/config_loader.h"
#include "race/race_runner.h"
#include "stack/agent.h"

namespace slipstream::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void StopNode(int signal) {
  g_stop.store(true);
  std::signal(signal, SIG_DFL);
}

struct StackState {
  bool ros2 = false;
  std::string scenario = "aichallenge2021-train";
  std::string preset, config;
  std::vector<std::string> sets;
  dds::DriverTopics topics;
  double idle_timeout = 30.0;
};

int Run(const StackState& state) {
  if (!state.ros2) throw InputError("stack: --ros2 is the only way to run it (for now)");
  ros2::DdsTopicName(state.topics.command, "--command-topic");
  ros2::DdsTopicName(state.topics.odometry, "--odometry-topic");
  ros2::DdsTopicName(state.topics.points, "--points-topic");
  RaceConfigBuilder builder;
  if (!state.preset.empty()) builder.ApplyFile("builtin:" + state.preset);
  if (!state.config.empty()) builder.ApplyFile(state.config);
  for (const std::string& set : state.sets) builder.ApplyAssignment(set, "--set");
  const RaceConfig config = builder.Finish();
  const LoadedScenario loaded = LoadScenario(state.scenario);
  const RaceLines lines = RaceLinesFor(loaded, config);
  Agent agent(loaded.track, lines, StackParamsOf(config, loaded.scenario.vehicle));

  dds::RosParticipant participant({dds::DomainIdFromEnvironment(), "slipstream_stack"});
  // Reliable readers: a lockstep simulator waits for their acknowledgement of each scan.
  const int odometry =
      participant.AddReader(state.topics.odometry, ros2::OdometryType(), QosProfile::kDefault);
  const int points =
      participant.AddReader(state.topics.points, ros2::PointCloud2Type(), QosProfile::kDefault);
  const int score =
      participant.AddReader(state.topics.score, ros2::RaceScoreType(), QosProfile::kDefault);
  const int command = participant.AddWriter(state.topics.command, ros2::AckermannCommandType(),
                                            QosProfile::kDefault);
  std::cerr << fmt::format("slipstream stack: {} config on {}, domain {}: {} + {} -> {}\n",
                           config.name, loaded.scenario.name, participant.domain_id(),
                           state.topics.odometry, state.topics.points, state.topics.command);
  g_stop.store(false);
  std::signal(SIGINT, StopNode);
  std::signal(SIGTERM, StopNode);
  CdrWriter cdr;
  long long answered = 0, scans = 0;
  double idle = 0.0;
  constexpr double kPoll = 0.1;  // s between looks at the score and Ctrl-C while idle
  while (!g_stop.load()) {
    if (const auto end = participant.Take(score, 0.0)) {
      CdrReader r(end->data(), end->size(), state.topics.score);
      r.Int32();
      r.Uint32();
      r.String();
      const double time = r.Float64();
      fmt::print("stack: answered {} odometry messages and {} scans; race time {:.3f} s\n",
                 answered, scans, time);
      return 0;
    }
    const auto message = participant.Take(odometry, kPoll);
    if (!message) {
      idle += kPoll;
      if (idle >= state.idle_timeout) {
        std::cerr << fmt::format("slipstream stack: no odometry on {} for {:g} s\n",
                                 state.topics.odometry, state.idle_timeout);
        return 1;
      }
      continue;
    }
    idle = 0.0;
    // The scans a lockstep simulator sent before this odometry are here already, in order.
    while (const auto cloud = participant.Take(points, 0.0)) {
      agent.OnPointCloud(ros2::DecodePointCloud2(*cloud, state.topics.points));
      ++scans;
    }
    const msgs::Odometry o = ros2::DecodeOdometry(*message, state.topics.odometry);
    msgs::ControlCommand c = agent.OnOdometry(o);
    c.stamp = o.stamp;  // answers this odometry (the simulator matches the stamp)
    ros2::EncodeAckermannCommand(cdr, c, 0.0, 0.0);
    participant.Write(command, cdr.buffer());
    ++answered;
  }
  std::cerr << "slipstream stack: stopped\n";
  return 130;
}

}  // namespace

Command AddStackCommand(CLI::App& app) {
  auto state = std::make_shared<StackState>();
  CLI::App* cmd = app.add_subcommand(
      "stack",
      "Run this project's stack (any preset or config) as a ROS 2 node: it reads odometry and "
      "LiDAR and publishes AckermannControlCommand, for `race --driver ros2` (together they "
      "race as `race` does, bit for bit) or another simulator speaking ROS 2 (docs/ros2.md). "
      "It ends when /race/score arrives");
  cmd->add_flag("--ros2", state->ros2, "run as a ROS 2 node over DDS (domain ROS_DOMAIN_ID)")
      ->required();
  cmd->add_option("--scenario", state->scenario,
                  "the scenario whose track and car the stack plans for (default "
                  "aichallenge2021-train)");
  auto* preset = cmd->add_option("--preset", state->preset, "a shipped config: paper or slipstream")
                     ->check(CLI::IsMember(BuiltinConfigNames()));
  cmd->add_option("--config", state->config, "a config file (as race --config)")->excludes(preset);
  cmd->add_option("--set", state->sets, "PATH=VALUE: one config key (as race --set)");
  cmd->add_option("--command-topic", state->topics.command,
                  "the AckermannControlCommand topic published (default "
                  "/control/command/control_cmd)");
  cmd->add_option("--odometry-topic", state->topics.odometry,
                  "the nav_msgs/Odometry topic read (default /localization/kinematic_state)");
  cmd->add_option("--points-topic", state->topics.points,
                  "the LiDAR's PointCloud2 topic read (default /sensing/lidar/top/pointcloud_raw)");
  cmd->add_option("--idle-timeout", state->idle_timeout,
                  "exit with an error after this long without odometry (s, default 30)")
      ->check(CLI::Range(0.1, 86400.0));
  return {cmd, [state] { return Run(*state); }};
}

}  // namespace slipstream::cli
