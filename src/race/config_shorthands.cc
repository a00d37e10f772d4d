#include "race/config_shorthands.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "common/input_error.h"
#include "control/mpc.h"
#include "io/config_yaml.h"

namespace slipstream {
namespace {

std::string Nudge(const std::string& given) {
  if (given == "on") return "true";
  if (given == "off") return "false";
  throw InputError(fmt::format("--nudge '{}': expected on or off", given));
}

std::string Weights(const std::string& given) {
  if (given == "paper") return YamlConfigWriter::Write(PaperWeights());
  if (given == "baseline") return YamlConfigWriter::Write(BaselineWeights());
  throw InputError(fmt::format("--mpc-weights '{}': expected paper or baseline", given));
}

std::string Latency(const std::string& given) {
  if (given == "measured") return "{measured: true}";
  return fmt::format("{{perception: {}, measured: false}}", given);
}

constexpr std::array kShorthands = {
    ConfigShorthand{"--strategy", "paper|lanes|predictive", "planning.strategy",
                    "paper: the three lanes and the optimized line; lanes: the lanes only; "
                    "predictive: plans through the tracked cars' predictions"},
    ConfigShorthand{"--controller", "mpc|pure-pursuit", "control.controller", "the controller"},
    ConfigShorthand{"--mpc-solver", "constrained|unconstrained", "control.mpc.solver",
                    "constrained: box on a, steering, steering rate, speed (ADMM); "
                    "unconstrained: Cholesky, clipped"},
    ConfigShorthand{"--mpc-weights", "paper|baseline", "control.mpc.weights",
                    "paper: position and heading -25 %, speed x20; baseline: ours", &Weights},
    ConfigShorthand{"--mpc-model", "kinematic|dynamic", "control.mpc.model",
                    "kinematic (Autoware.Auto's) or dynamic (linear-tire bicycle with side slip "
                    "and yaw rate, from 10 m/s)"},
    ConfigShorthand{"--nudge", "on|off", "planning.nudge.enabled",
                    "shift the path up to 2 m sideways, within the track, away from a car that "
                    "reaches into the lane",
                    &Nudge},
    ConfigShorthand{
        "--nudge-clearance", "M", "planning.nudge.clearance",
        "metres from the ego's centre line the nudge keeps to any point of another car"},
    ConfigShorthand{"--lidar", "PRESET", "lidar", "competition, vlp32 or os128"},
    ConfigShorthand{"--perception-latency", "S|measured", "latency",
                    "seconds from a scan to the planner (0.7 replays the paper's clustering), or "
                    "'measured' (the compute time; not repeatable)",
                    &Latency},
    ConfigShorthand{"--pause-scans", "N", "planning.selector.pause_scans",
                    "scans without a second switch after a switch (the paper's 10 s is 100)"},
    ConfigShorthand{"--optimized-gate", "S", "planning.selector.optimized_gate",
                    "seconds from the start before the optimized line may be used"},
    ConfigShorthand{"--grip-scale", "F", "planning.lines.grip_scale",
                    "plan each line's speed profile with the tires' friction times this"},
    ConfigShorthand{"--speed-scale", "F", "planning.lines.speed_scale",
                    "planned speed = this x each line's speed profile"},
    ConfigShorthand{"--log-compression", "zstd|lz4|none", "logging.mcap_compression",
                    "chunk compression of the MCAP log"},
};

// Each is faults.<the kind with underscores> (race/faults.h).
constexpr std::array<std::string_view, 8> kFaultKinds = {
    "lidar-dropout", "scan-loss",     "latency-spike",    "odometry-noise",
    "odometry-jump", "odometry-loss", "qp-iteration-cap", "controller-nan"};

}  // namespace

std::span<const ConfigShorthand> ConfigShorthands() { return kShorthands; }

std::span<const std::string_view> FaultKinds() { return kFaultKinds; }

std::string FaultAssignment(const std::string& given) {
  const std::size_t eq = given.find('=');
  const std::string kind = given.substr(0, eq);
  if (std::find(kFaultKinds.begin(), kFaultKinds.end(), kind) == kFaultKinds.end()) {
    std::string list;
    for (const std::string_view k : kFaultKinds)
      list += (list.empty() ? "" : ", ") + std::string(k);
    throw InputError(fmt::format("--fault '{}': the kind must be one of {}", given, list));
  }
  if (eq == std::string::npos || eq + 1 == given.size()) {
    throw InputError(fmt::format("--fault '{}': expected KIND=VALUE ({}=0.1)", given, kind));
  }
  std::string key = kind;
  std::replace(key.begin(), key.end(), '-', '_');
  return "faults." + key + given.substr(eq);
}

}  // namespace slipstream
