#include <fmt/format.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "io/scenario_yaml.h"
#include "python/src/bindings.h"
#include "race/config_loader.h"
#include "race/race_runner.h"
#include "sim/scenario_generator.h"
#include "track/builtin_tracks.h"

namespace py = pybind11;

namespace slipstream::python {
namespace {

// A config as `race` takes it (ConfigFile), then PATH=VALUE assignments (as --set).
RaceConfig BuildConfig(const std::string& config, const std::vector<std::string>& sets) {
  RaceConfigBuilder builder;
  if (!config.empty()) builder.ApplyFile(ConfigFile(config));
  for (const std::string& set : sets) builder.ApplyAssignment(set, "set");
  return builder.Finish();
}

// A scenario by name or file, or from a scenario file's text (`name_or_file` then labels it).
LoadedScenario Scenario(const std::string& name_or_file, const std::string& yaml) {
  return yaml.empty() ? LoadScenario(name_or_file) : LoadScenarioText(yaml, name_or_file);
}

}  // namespace

std::string ConfigFile(const std::string& config) {
  const std::vector<std::string> presets = BuiltinConfigNames();
  const bool preset = std::find(presets.begin(), presets.end(), config) != presets.end();
  return preset ? "builtin:" + config : config;
}

void BindRace(py::module_& m) {
  m.def("builtin_scenarios", &BuiltinScenarioNames);
  m.def("builtin_configs", &BuiltinConfigNames);
  m.def(
      "generate_scenario",
      [](std::uint64_t seed) {
        const Track track = LoadBuiltinImsTrack();
        return FormatScenarioYaml(GenerateScenario(track, seed));
      },
      py::arg("seed"));
  m.def(
      "check_scenario",
      [](const std::string& name_or_file, const std::string& yaml) {
        return Scenario(name_or_file, yaml).scenario.name;
      },
      py::arg("scenario"), py::arg("yaml") = "");
  m.def(
      "print_config",
      [](const std::string& config, const std::vector<std::string>& sets) {
        return FormatRaceConfig(BuildConfig(config, sets));
      },
      py::arg("config") = "", py::arg("sets") = std::vector<std::string>{});
  // The race and its free lap with the stack; the `race --json` object as text.
  m.def(
      "race_json",
      [](const std::string& scenario, const std::string& yaml, const std::string& config,
         const std::vector<std::string>& sets, bool no_npcs, const std::string& cache) {
        const RaceConfig race_config = BuildConfig(config, sets);
        const LoadedScenario loaded = Scenario(scenario, yaml);
        RaceOptions options;
        options.scenario = scenario;
        options.no_npcs = no_npcs;
        options.cache_dir = cache;
        // Ctrl-C in Python ends the race at the next step, as in the CLI.
        // (Asked before every physics step: the interpreter is asked once a simulated second.)
        options.stop_requested = [calls = 0]() mutable {
          if (++calls % 500 != 0) return false;
          py::gil_scoped_acquire acquire;
          return PyErr_CheckSignals() != 0;
        };
        RaceSummary summary;
        {
          py::gil_scoped_release release;
          summary = RunRaceWithFreeLap(loaded, race_config, options);
        }
        if (summary.interrupted) throw py::error_already_set();
        return ToJson(summary).dump();
      },
      py::arg("scenario"), py::arg("yaml") = "", py::arg("config") = "",
      py::arg("sets") = std::vector<std::string>{}, py::arg("no_npcs") = false,
      py::arg("cache") = "");
}

}  // namespace slipstream::python
