#include "io/yaml_reader.h"

#include <fmt/format.h>

#include <cmath>

#include "common/input_error.h"
#include "common/quoted.h"

namespace slipstream {

YAML::Node ParseYaml(std::string_view text, const std::string& file) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    // yaml-cpp's message may quote the offending character raw (a newline, a control byte).
    throw InputError(fmt::format("{}:{}: not valid YAML: {}", file, e.mark.line + 1,
                                 PrintableInput(e.msg, 120)));
  }
}

YamlReader::YamlReader(std::string file, const YAML::Node& node, std::string path,
                       std::initializer_list<std::string_view> allowed)
    : file_(std::move(file)), node_(node), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw InputError(fmt::format("{}:{}: {}must be a mapping of keys to values", file_,
                                 node_.Mark().line + 1, path_.empty() ? "the file " : path_ + " "));
  }
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      throw InputError(fmt::format("{}:{}: {}keys must be names, not a list or a mapping", file_,
                                   kv.first.Mark().line + 1, path_.empty() ? "" : path_ + ": "));
    }
    const std::string key = kv.first.Scalar();
    bool known = false;
    for (const std::string_view a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (const std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw InputError(fmt::format("{}:{}: unknown key {} (allowed here: {})", file_,
                                   kv.first.Mark().line + 1, QuotedInput(Field(key), 60), list));
    }
  }
}

std::string YamlReader::Field(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

bool YamlReader::Has(std::string_view key) const {
  return static_cast<bool>(node_[std::string(key)]);
}

void YamlReader::Fail(std::string_view key, const std::string& rule) const {
  const YAML::Node value = node_[std::string(key)];
  const int line = (value ? value.Mark().line : node_.Mark().line) + 1;
  throw InputError(fmt::format("{}:{}: {}: {}", file_, line, Field(key), rule));
}

void YamlReader::FailAt(const YAML::Node& at, const std::string& field,
                        const std::string& rule) const {
  throw InputError(fmt::format("{}:{}: {}: {}", file_, at.Mark().line + 1, field, rule));
}

double YamlReader::Number(std::string_view key) const {
  if (!Has(key)) Fail(key, "is required");
  const YAML::Node value = node_[std::string(key)];
  double v = 0.0;
  try {
    v = value.as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, fmt::format("must be a number, got {}",
                          value.IsScalar() ? QuotedInput(value.Scalar()) : "a collection"));
  }
  if (!std::isfinite(v)) Fail(key, "must be finite");
  return v;
}

double YamlReader::Number(std::string_view key, double fallback) const {
  return Has(key) ? Number(key) : fallback;
}

std::string YamlReader::String(std::string_view key) const {
  if (!Has(key)) Fail(key, "is required");
  const YAML::Node value = node_[std::string(key)];
  if (!value.IsScalar()) Fail(key, "must be a string");
  // A CRLF file's flow mapping keeps the \r in `{csv: npc1.csv\r}`: a path no file has.
  if (!HasNoControlCharacter(value.Scalar())) {
    Fail(key, fmt::format("{}, got {}", kControlCharacterRule, QuotedInput(value.Scalar())));
  }
  return value.Scalar();
}

std::string YamlReader::String(std::string_view key, const std::string& fallback) const {
  return Has(key) ? String(key) : fallback;
}

YAML::Node YamlReader::Node(std::string_view key) const { return node_[std::string(key)]; }

YamlReader YamlReader::Child(std::string_view key,
                             std::initializer_list<std::string_view> allowed) const {
  return YamlReader(file_, node_[std::string(key)], Field(key), allowed);
}

}  // namespace slipstream
