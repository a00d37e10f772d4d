#pragma once

#include <span>
#include <string>
#include <string_view>

namespace slipstream {

/// A race option that stands for one config key (`race --grip-scale 0.9` is `race --set
/// planning.lines.grip_scale=0.9`): the one table of them, which the race command's options, its
/// help and docs/cli.md follow.
struct ConfigShorthand {
  std::string_view option;  ///< "--grip-scale"
  std::string_view value;   ///< the value's name in the help: "F", "paper|lanes"
  std::string_view path;    ///< the key it sets (a leaf, or a struct for a YAML mapping)
  std::string_view help;
  /// The key's YAML value for the option's value (null: the value as given). Throws InputError
  /// for a value the option does not take.
  std::string (*to_yaml)(const std::string& given) = nullptr;
};

std::span<const ConfigShorthand> ConfigShorthands();

/// `race --fault KIND=VALUE`'s kinds (lidar-dropout, scan-loss, ...), in the order of the help.
std::span<const std::string_view> FaultKinds();

/// "faults.scan_loss=0.1" for "scan-loss=0.1" (the config key of `race --fault`); throws
/// InputError naming the kinds for a kind that is not one, or a missing value.
std::string FaultAssignment(const std::string& given);

}  // namespace slipstream
