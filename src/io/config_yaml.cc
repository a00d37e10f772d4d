#include "io/config_yaml.h"

#include <fmt/format.h>

#include <cmath>

#include "common/input_error.h"
#include "common/quoted.h"

namespace slipstream {

std::string FormatConfigValue(double value) { return fmt::format("{}", value); }
std::string FormatConfigValue(int value) { return fmt::format("{}", value); }
std::string FormatConfigValue(bool value) { return value ? "true" : "false"; }
std::string FormatConfigValue(const std::string& value) { return value; }

std::string YamlConfigReader::Path(std::string_view name) const {
  const std::string& prefix = stack_.back().path;
  return prefix.empty() ? std::string(name) : prefix + "." + std::string(name);
}

std::string YamlConfigReader::Where(const YAML::Node& node) const {
  return lines_ ? fmt::format("{}:{}", source_, node.Mark().line + 1) : source_;
}

void YamlConfigReader::Fail(const YAML::Node& node, const std::string& path,
                            const std::string& rule) const {
  throw InputError(fmt::format("{}: {}: {}", Where(node), path, rule));
}

void YamlConfigReader::CheckKeys(const YAML::Node& map, const std::string& path,
                                 const std::vector<std::string>& allowed) const {
  if (!map.IsMap()) {
    throw InputError(fmt::format("{}: {} must be a mapping of keys to values", Where(map),
                                 path.empty() ? "the config" : path));
  }
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) {
      throw InputError(fmt::format("{}: {}keys must be names, not a list or a mapping",
                                   Where(kv.first), path.empty() ? "" : path + ": "));
    }
    const std::string key = kv.first.Scalar();
    bool known = false;
    for (const std::string& a : allowed) known = known || a == key;
    if (known) continue;
    const std::string full = path.empty() ? key : path + "." + key;
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    // The same name elsewhere in the tree: probably the key meant.
    std::string elsewhere;
    for (const std::string& p : all_paths_) {
      if (p == key || p.ends_with("." + key)) elsewhere += (elsewhere.empty() ? "" : " or ") + p;
    }
    throw InputError(fmt::format("{}: unknown key {} (allowed here: {}){}", Where(kv.first),
                                 QuotedInput(full, 60), list,
                                 elsewhere.empty() ? "" : "; did you mean " + elsewhere + "?"));
  }
}

namespace {

std::string Shown(const YAML::Node& node) {
  return node.IsScalar() ? QuotedInput(node.Scalar()) : node.IsNull() ? "nothing" : "a collection";
}

}  // namespace

void YamlConfigReader::ReadScalar(const YAML::Node& node, const std::string& path,
                                  double& value) const {
  if (!node.IsScalar()) Fail(node, path, "must be a number, got " + Shown(node));
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(node, path, "must be a number, got " + Shown(node));
  }
  if (!std::isfinite(value)) Fail(node, path, "must be finite, got " + Shown(node));
}

void YamlConfigReader::ReadScalar(const YAML::Node& node, const std::string& path,
                                  int& value) const {
  if (!node.IsScalar()) Fail(node, path, "must be an integer, got " + Shown(node));
  try {
    value = node.as<int>();
  } catch (const YAML::Exception&) {
    Fail(node, path, "must be an integer, got " + Shown(node));
  }
}

void YamlConfigReader::ReadScalar(const YAML::Node& node, const std::string& path,
                                  bool& value) const {
  // YAML 1.2's booleans only: yaml-cpp would also take yes/no/on/off.
  if (node.IsScalar() && (node.Scalar() == "true" || node.Scalar() == "false")) {
    value = node.Scalar() == "true";
    return;
  }
  Fail(node, path, "must be true or false, got " + Shown(node));
}

void YamlConfigReader::ReadScalar(const YAML::Node& node, const std::string& path,
                                  std::string& value) const {
  if (!node.IsScalar()) Fail(node, path, "must be a string, got " + Shown(node));
  if (!HasNoControlCharacter(node.Scalar())) {
    Fail(node, path, std::string(kControlCharacterRule) + ", got " + Shown(node));
  }
  value = node.Scalar();
}

void YamlConfigReader::Record(const YAML::Node& node, const std::string& path) {
  if (origins_ != nullptr) (*origins_)[path] = Where(node);
}

void YamlConfigWriter::Plain(const std::string& text) { out_ << text; }

std::string YamlConfigWriter::CommentLines(std::string_view comment) {
  std::string out;
  while (!comment.empty()) {
    const std::size_t end = comment.find('\n');
    out += "# " + std::string(comment.substr(0, end)) + "\n";
    if (end == std::string_view::npos) break;
    comment.remove_prefix(end + 1);
  }
  return out;
}

}  // namespace slipstream
