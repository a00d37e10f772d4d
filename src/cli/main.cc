// The `slipstream` command: thin wiring from options to the libraries. Every user-input problem
// ends here as one line on stderr and exit code 2.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <vector>

#include "cli/commands.h"
#include "common/input_error.h"
#include "slipstream_version.h"

int main(int argc, char** argv) {
  CLI::App app{
      "slipstream: an autonomous-racing stack and race simulator (the winning entry of the 3rd "
      "Japan Automotive AI Challenge, rebuilt in C++)"};
  app.set_version_flag("--version", "slipstream " SLIPSTREAM_VERSION);
  app.require_subcommand(1);
  const std::vector<slipstream::cli::Command> commands = {
      slipstream::cli::AddTrackCommand(app),
      slipstream::cli::AddScenarioCommand(app),
      slipstream::cli::AddSimCommand(app),
      slipstream::cli::AddLidarCommand(app),
      slipstream::cli::AddPerceptionEvalCommand(app),
      slipstream::cli::AddRacelineCommand(app),
      slipstream::cli::AddLaptimeCommand(app),
      slipstream::cli::AddRaceCommand(app),
      slipstream::cli::AddSweepCommand(app),
      slipstream::cli::AddBenchCommand(app)};
  try {
    app.parse(argc, argv);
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
  } catch (const slipstream::InputError& e) {
    fmt::print(stderr, "slipstream: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "slipstream: internal error: {}\n", e.what());
    return 1;
  }
}
