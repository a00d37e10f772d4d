#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "io/config_yaml.h"
#include "race/race_config.h"

namespace slipstream {

/// The shipped configs, `builtin:NAME` (data/presets/NAME.yaml): paper, slipstream.
std::vector<std::string> BuiltinConfigNames();

/// A race's config, built in layers: RaceConfig's defaults, then a config file, then single keys
/// (`--set PATH=VALUE`, the race command's shorthand options), each read strictly as a layer on
/// the one before. Finish() validates the result; a bad value's message names the file and line
/// (or the option) that set it and the key's full path.
class RaceConfigBuilder {
 public:
  /// A config file: `builtin:NAME` or a path. Without a `name` key, the config is named after
  /// the file.
  void ApplyFile(const std::string& file_or_builtin);
  /// A config file's text; `file` names it in messages.
  void ApplyText(std::string_view yaml, const std::string& file);
  /// "planning.selector.pause_scans=20": the value is YAML (a number, a word, true, or a mapping
  /// such as {lateral: 1, heading: 2} for a struct). `origin` names it in messages ("--set").
  void ApplyAssignment(const std::string& assignment, const std::string& origin);
  /// One key (a leaf or a struct) set to a YAML value; `origin` names it in messages.
  void ApplyKey(const std::string& path, const std::string& yaml_value, const std::string& origin);

  /// The config, validated: throws InputError "ORIGIN: PATH: RULE".
  RaceConfig Finish() const;

 private:
  RaceConfig config_;
  ConfigOrigins origins_;
};

/// The YAML `race --print-config` writes: every key, so that reading it back gives this config
/// bit for bit.
std::string FormatRaceConfig(const RaceConfig& config);

}  // namespace slipstream
