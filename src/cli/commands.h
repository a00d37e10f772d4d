#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace slipstream::cli {

/// A subcommand and the function that runs it after parsing (returns the process exit code).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command AddTrackCommand(CLI::App& app);
Command AddBenchCommand(CLI::App& app);
Command AddSimCommand(CLI::App& app);
Command AddScenarioCommand(CLI::App& app);
Command AddLidarCommand(CLI::App& app);
Command AddPerceptionEvalCommand(CLI::App& app);
Command AddRacelineCommand(CLI::App& app);
Command AddLaptimeCommand(CLI::App& app);
Command AddRaceCommand(CLI::App& app);
Command AddSweepCommand(CLI::App& app);
/// `ggv`: the car's g-g-v envelope from its vehicle file.
Command AddGgvCommand(CLI::App& app);

/// `ros2-idl`: the IDL of the ROS 2 types for plain-DDS peers.
Command AddRos2IdlCommand(CLI::App& app);
/// `stack --ros2`: the stack as a ROS 2 node.
Command AddStackCommand(CLI::App& app);
/// `sweep-worker`: a sweep's worker process (race/worker_pool.h), hidden from --help.
Command AddSweepWorkerCommand(CLI::App& app);
/// `sweep report`, a subcommand of `sweep`.
Command AddSweepReportCommand(CLI::App& sweep);

}  // namespace slipstream::cli
