#pragma once

#include <yaml-cpp/yaml.h>

#include <concepts>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "common/enum_names.h"
#include "common/quoted.h"

namespace slipstream {

/// Config structs are plain structs with documented defaults and a member
///
///   template <typename Archive> void Serialize(Archive& a) {
///     a.Visit("pause_scans", pause_scans);       // double, int, bool, std::string, a struct
///     a.Visit("solver", solver, kMpcSolverNames);  // an enum, by its names
///   }
///
/// (Drake's pattern: the struct says which fields are its config and under which names; the
/// archives below read them from YAML strictly, write them back and list them, without the
/// struct knowing YAML.) A field not visited is not config: it is derived (from the vehicle, say).

namespace config_internal {
// Visits nothing; only there to ask whether a type has Serialize.
struct ProbeArchive {
  template <typename T>
  void Visit(std::string_view, T&) {}
  template <typename E, std::size_t N>
  void Visit(std::string_view, E&, const EnumNames<E, N>&) {}
};
}  // namespace config_internal

template <typename T>
concept ConfigStruct = requires(T& t, config_internal::ProbeArchive& a) {
  t.Serialize(a);
};

/// One leaf of a config tree: its dotted path, its kind ("number", "integer", "boolean",
/// "string", or "a | b | c" for an enum) and its value as the YAML writer writes it.
struct ConfigKey {
  std::string path;
  std::string kind;
  std::string value;
};

/// The text a value has in a config file: shortest round-trip decimal for doubles (so that
/// writing and reading a config back gives the same bits), true/false, the enum's name.
std::string FormatConfigValue(double value);
std::string FormatConfigValue(int value);
std::string FormatConfigValue(bool value);
std::string FormatConfigValue(const std::string& value);

/// Lists every leaf of a config tree, depth first in the order Serialize visits them.
class ConfigKeyLister {
 public:
  template <typename T>
  void Visit(std::string_view name, T& value) {
    const std::string path = Path(name);
    if constexpr (ConfigStruct<T>) {
      const std::string saved = prefix_;
      prefix_ = path;
      value.Serialize(*this);
      prefix_ = saved;
    } else {
      keys_.push_back({path, Kind<T>(), FormatConfigValue(value)});
    }
  }
  template <typename E, std::size_t N>
  void Visit(std::string_view name, E& value, const EnumNames<E, N>& names) {
    std::string kind;
    for (const auto& n : names) kind += (kind.empty() ? "" : " | ") + std::string(n.name);
    keys_.push_back({Path(name), kind, std::string(NameOf(names, value))});
  }
  std::vector<ConfigKey> Take() { return std::move(keys_); }

 private:
  std::string Path(std::string_view name) const {
    return prefix_.empty() ? std::string(name) : prefix_ + "." + std::string(name);
  }
  template <typename T>
  static std::string Kind() {
    if constexpr (std::is_same_v<T, double>) return "number";
    if constexpr (std::is_same_v<T, int>) return "integer";
    if constexpr (std::is_same_v<T, bool>) return "boolean";
    if constexpr (std::is_same_v<T, std::string>) return "string";
  }
  std::string prefix_;
  std::vector<ConfigKey> keys_;
};

template <ConfigStruct T>
std::vector<ConfigKey> ListConfigKeys(T config) {
  ConfigKeyLister lister;
  config.Serialize(lister);
  return lister.Take();
}

/// Where each leaf of a config was last set: its path → "FILE:LINE" or the option that set it
/// ("--set planning.selector.pause_scans=20"). Paths never set keep their defaults.
using ConfigOrigins = std::map<std::string, std::string>;

/// Reads YAML into a config struct strictly, as a layer on what the struct holds: a key given
/// replaces that field, a key not given keeps it. An unknown key (with the keys allowed there and,
/// when the name exists elsewhere in the tree, where), a value of the wrong type, a non-finite
/// number or a key without a value is an InputError "SOURCE: PATH: RULE" (SOURCE is FILE:LINE for
/// a file). Ranges are the config's Validate's, checked after every layer is read.
class YamlConfigReader {
 public:
  /// `source`: the file's name (messages add the line) or, with `lines` false, the option the
  /// YAML came from. `origins` (may be null) records where each key read was set.
  YamlConfigReader(std::string source, bool lines, ConfigOrigins* origins)
      : source_(std::move(source)), lines_(lines), origins_(origins) {}

  /// `root` must be a mapping (or empty: nothing to read).
  template <ConfigStruct T>
  void Read(const YAML::Node& root, T& config) {
    if (!root || root.IsNull()) return;
    all_paths_.clear();
    for (const ConfigKey& k : ListConfigKeys(config)) all_paths_.push_back(k.path);
    stack_ = {{root, ""}};
    CheckKeys(root, "", FieldNames(config));
    config.Serialize(*this);
    stack_.clear();
  }

  template <typename T>
  void Visit(std::string_view name, T& value) {
    const YAML::Node node = Child(name);
    if (!node) return;
    const std::string path = Path(name);
    if constexpr (ConfigStruct<T>) {
      if (!node.IsMap()) Fail(node, path, "must be a mapping of keys to values");
      CheckKeys(node, path, FieldNames(value));
      stack_.push_back({node, path});
      value.Serialize(*this);
      stack_.pop_back();
    } else {
      ReadScalar(node, path, value);
      Record(node, path);
    }
  }
  template <typename E, std::size_t N>
  void Visit(std::string_view name, E& value, const EnumNames<E, N>& names) {
    const YAML::Node node = Child(name);
    if (!node) return;
    const std::string path = Path(name);
    std::string text;
    ReadScalar(node, path, text);
    const std::optional<E> v = ValueOf(names, text);
    if (!v) Fail(node, path, "must be " + ListNames(names) + ", got " + QuotedInput(text));
    value = *v;
    Record(node, path);
  }

 private:
  struct Frame {
    YAML::Node node;
    std::string path;
  };
  // The names a struct's Serialize visits at its own level.
  struct NameCollector {
    std::vector<std::string> names;
    template <typename T>
    void Visit(std::string_view name, T&) {
      names.emplace_back(name);
    }
    template <typename E, std::size_t N>
    void Visit(std::string_view name, E&, const EnumNames<E, N>&) {
      names.emplace_back(name);
    }
  };
  template <typename T>
  static std::vector<std::string> FieldNames(T value) {
    NameCollector c;
    value.Serialize(c);
    return c.names;
  }

  std::string Path(std::string_view name) const;
  // The key's value in the current mapping, without adding the key (const access).
  YAML::Node Child(std::string_view name) const {
    const YAML::Node& map = stack_.back().node;
    return map[std::string(name)];
  }
  void CheckKeys(const YAML::Node& map, const std::string& path,
                 const std::vector<std::string>& allowed) const;
  void ReadScalar(const YAML::Node& node, const std::string& path, double& value) const;
  void ReadScalar(const YAML::Node& node, const std::string& path, int& value) const;
  void ReadScalar(const YAML::Node& node, const std::string& path, bool& value) const;
  void ReadScalar(const YAML::Node& node, const std::string& path, std::string& value) const;
  void Record(const YAML::Node& node, const std::string& path);
  std::string Where(const YAML::Node& node) const;
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& path,
                         const std::string& rule) const;

  std::string source_;
  bool lines_;
  ConfigOrigins* origins_;
  std::vector<Frame> stack_;
  std::vector<std::string> all_paths_;
};

/// Writes every leaf of a config as YAML, nested as the structs are (block style), each value as
/// FormatConfigValue gives it: reading the text back gives the same config bit for bit.
class YamlConfigWriter {
 public:
  /// `comment` (lines separated by \n) goes first, each line as a YAML comment.
  template <ConfigStruct T>
  static std::string Write(T config, std::string_view comment = {}) {
    YamlConfigWriter w;
    w.out_ << YAML::BeginMap;
    config.Serialize(w);
    w.out_ << YAML::EndMap;
    return CommentLines(comment) + w.out_.c_str() + "\n";
  }

  template <typename T>
  void Visit(std::string_view name, T& value) {
    out_ << YAML::Key << std::string(name) << YAML::Value;
    if constexpr (ConfigStruct<T>) {
      out_ << YAML::BeginMap;
      value.Serialize(*this);
      out_ << YAML::EndMap;
    } else if constexpr (std::is_same_v<T, std::string>) {
      out_ << value;
    } else {
      Plain(FormatConfigValue(value));
    }
  }
  template <typename E, std::size_t N>
  void Visit(std::string_view name, E& value, const EnumNames<E, N>& names) {
    out_ << YAML::Key << std::string(name) << YAML::Value << std::string(NameOf(names, value));
  }

 private:
  void Plain(const std::string& text);
  static std::string CommentLines(std::string_view comment);
  YAML::Emitter out_;
};

}  // namespace slipstream
