#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/track_source.h"
#include "common/text_file.h"
#include "io/scenario_yaml.h"
#include "sim/scenario_generator.h"

namespace slipstream::cli {
namespace {

struct ScenarioState {
  unsigned long long seed = 0;
  std::string out;
  std::string name;
};

int RunGenerate(const ScenarioState& state) {
  const Track track = LoadSelectedTrack({});
  const ScenarioSpec spec = GenerateScenario(track, state.seed);
  const std::string yaml = FormatScenarioYaml(spec);
  // Prove it loads before handing it out.
  LoadScenarioText(yaml, "generated");
  if (state.out.empty()) {
    std::cout << yaml;
  } else {
    WriteTextFile(state.out, yaml);
    fmt::print(stderr, "wrote {} (seed {})\n", state.out, state.seed);
  }
  return 0;
}

int RunList() {
  for (const std::string& name : BuiltinScenarioNames()) fmt::print("{}\n", name);
  return 0;
}

}  // namespace

Command AddScenarioCommand(CLI::App& app) {
  auto state = std::make_shared<ScenarioState>();
  CLI::App* cmd = app.add_subcommand("scenario", "Generate and list race scenarios");
  cmd->require_subcommand(1);
  CLI::App* gen = cmd->add_subcommand(
      "generate",
      "Write an 'unknown NPC' scenario on the built-in IMS map: five NPCs on the training grid, on "
      "inner/center/outer lines, speeds uniform in 30-48 m/s, maybe a speed change and a lane "
      "change "
      "each (docs/simulator.md, 'Generated scenarios'). The same seed gives the same scenario");
  gen->add_option("--seed", state->seed, "seed of the scenario's random draws")->required();
  gen->add_option("--out", state->out, "output YAML file (default: standard output)");
  CLI::App* list = cmd->add_subcommand("list", "List the built-in scenarios");
  return {cmd, [state, gen, list]() {
            if (gen->parsed()) return RunGenerate(*state);
            if (list->parsed()) return RunList();
            return 2;
          }};
}

}  // namespace slipstream::cli
