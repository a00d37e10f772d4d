#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sim/scenario.h"
#include "sim/scenario_spec.h"
#include "track/track.h"

namespace slipstream {

/// Where a scenario's relative file references are looked up: a directory, or the embedded data
/// directory of a built-in scenario.
struct ScenarioLocation {
  bool embedded = false;
  std::string dir;  ///< a directory on disk, or a path inside data/ when embedded
};

/// Parses a scenario file (format: docs/formats.md, "Scenario files"). Strict: unknown keys,
/// missing required keys, wrong types and impossible values are InputErrors naming FILE:LINE and
/// the key.
ScenarioSpec ParseScenarioYaml(std::string_view text, const std::string& file);
std::string FormatScenarioYaml(const ScenarioSpec& spec);

/// A scenario with its track and everything resolved.
struct LoadedScenario {
  ScenarioSpec spec;
  Track track;
  Scenario scenario;
};

/// Reads the files the spec refers to, builds the track and the NPC routes, checks the ego's start
/// is on the track.
LoadedScenario ResolveScenario(const ScenarioSpec& spec, const ScenarioLocation& location,
                               const std::string& file);
/// The two halves of ResolveScenario: the spec's track, and the rest on a track already built
/// (the spec's own, or one shared by many scenarios on the same map: generated ones).
Track BuildScenarioTrack(const ScenarioSpec& spec, const ScenarioLocation& location,
                         const std::string& file);
Scenario ResolveScenarioOn(const Track& track, const ScenarioSpec& spec,
                           const ScenarioLocation& location, const std::string& file);

/// The built-in scenarios, by name.
std::vector<std::string> BuiltinScenarioNames();
/// A built-in scenario by name, or a scenario file by path.
LoadedScenario LoadScenario(const std::string& name_or_file);
/// A scenario file's text (`label` names it in messages; its references resolve from the working
/// directory).
LoadedScenario LoadScenarioText(std::string_view yaml, const std::string& label);

}  // namespace slipstream
