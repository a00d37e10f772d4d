#include "cli/command_line.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <exception>

#include "cli/commands.h"
#include "common/input_error.h"
#include "slipstream_version.h"

namespace slipstream::cli {

int RunCommandLine(std::vector<std::string> argv) {
  // A fresh App each call: every option's default comes back for the next race of a worker.
  CLI::App app{
      "slipstream: an autonomous-racing stack and race simulator (the winning entry of the 3rd "
      "Japan Automotive AI Challenge, rebuilt in C++)"};
  app.set_version_flag("--version", "slipstream " SLIPSTREAM_VERSION);
  app.require_subcommand(1);
  const std::vector<Command> commands = {
      AddTrackCommand(app),   AddScenarioCommand(app),       AddSimCommand(app),
      AddLidarCommand(app),   AddPerceptionEvalCommand(app), AddRacelineCommand(app),
      AddLaptimeCommand(app), AddRaceCommand(app),           AddSweepCommand(app),
      AddBenchCommand(app),   AddRos2IdlCommand(app),        AddGgvCommand(app),
      AddStackCommand(app),   AddSweepWorkerCommand(app)};
  std::vector<char*> c_argv;
  for (std::string& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  try {
    app.parse(static_cast<int>(argv.size()), c_argv.data());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "slipstream: {} (see --help)\n", e.what());
    return 2;
  }
  try {
    for (const auto& command : commands) {
      if (command.app->parsed()) return command.run();
    }
    return 2;
  } catch (const InputError& e) {
    fmt::print(stderr, "slipstream: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "slipstream: internal error: {}\n", e.what());
    return 1;
  }
}

}  // namespace slipstream::cli
