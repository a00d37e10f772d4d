#include "race/config_loader.h"

#include <fmt/format.h>

#include "common/input_error.h"
#include "common/text_file.h"
#include "data/embedded_data.h"
#include "io/yaml_reader.h"

namespace slipstream {
namespace {

constexpr std::string_view kBuiltin = "builtin:";

std::string PresetPath(std::string_view name) { return fmt::format("presets/{}.yaml", name); }

}  // namespace

std::vector<std::string> BuiltinConfigNames() {
  std::vector<std::string> names;
  for (const std::string_view path : EmbeddedDataFiles()) {
    if (path.starts_with("presets/") && path.ends_with(".yaml")) {
      names.emplace_back(path.substr(8, path.size() - 8 - 5));
    }
  }
  return names;
}

void RaceConfigBuilder::ApplyFile(const std::string& file) {
  if (file.starts_with(kBuiltin)) {
    const std::string name = file.substr(kBuiltin.size());
    const auto text = EmbeddedDataFile(PresetPath(name));
    if (!text) {
      std::string known;
      for (const std::string& n : BuiltinConfigNames()) known += (known.empty() ? "" : ", ") + n;
      throw InputError(
          fmt::format("config '{}': no such built-in config (built-in: {})", file, known));
    }
    ApplyText(*text, file);
    return;
  }
  ApplyText(ReadTextFile(file), file);
}

void RaceConfigBuilder::ApplyText(std::string_view yaml, const std::string& file) {
  const YAML::Node root = ParseYaml(yaml, file);
  const bool named = root.IsMap() && root["name"];
  YamlConfigReader(file, true, &origins_).Read(root, config_);
  if (!named) config_.name = file;
}

void RaceConfigBuilder::ApplyAssignment(const std::string& assignment, const std::string& origin) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(fmt::format("{} '{}': expected PATH=VALUE (planning.selector.pause_scans=20)",
                                 origin, assignment));
  }
  ApplyKey(assignment.substr(0, eq), assignment.substr(eq + 1),
           fmt::format("{} {}", origin, assignment));
}

void RaceConfigBuilder::ApplyKey(const std::string& path, const std::string& yaml_value,
                                 const std::string& origin) {
  YAML::Node value;
  try {
    value = YAML::Load(yaml_value);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}: the value is not valid YAML: {}", origin, e.msg));
  }
  if (!value || value.IsNull()) throw InputError(fmt::format("{}: no value given", origin));
  // {a: {b: {c: value}}} for "a.b.c", read as a layer like a file with one key.
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (parts.back().empty()) {
      throw InputError(fmt::format("{}: '{}' is not a key path (a.b.c)", origin, path));
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node root = value;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
    YAML::Node parent(YAML::NodeType::Map);
    parent[*it] = root;
    root = parent;
  }
  YamlConfigReader(origin, false, &origins_).Read(root, config_);
}

RaceConfig RaceConfigBuilder::Finish() const {
  const std::string error = Validate(config_);
  if (error.empty()) return config_;
  const std::string path = error.substr(0, error.find(':'));
  // Where the bad key was set; for a rule between keys (one of two that must be ordered), where
  // the nearest key to it was.
  std::string where;
  std::size_t best = 0;
  for (const auto& [key, origin] : origins_) {
    std::size_t common = 0;
    while (common < key.size() && common < path.size() && key[common] == path[common]) ++common;
    if (key == path) {
      where = origin;
      break;
    }
    if (common > best) {
      best = common;
      where = origin;
    }
  }
  throw InputError(where.empty() ? fmt::format("config: {}", error)
                                 : fmt::format("{}: {}", where, error));
}

std::string FormatRaceConfig(const RaceConfig& config) {
  return YamlConfigWriter::Write(
      config,
      "slipstream race config: every key, its default, unit and range in docs/config.md.\n"
      "`slipstream race --config FILE` reads it back; a file may also give only the keys it "
      "changes.");
}

}  // namespace slipstream
