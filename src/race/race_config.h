#pragma once

#include <string>

#include "common/enum_names.h"
#include "io/mcap_writer.h"
#include "perception/pipeline.h"
#include "planning/planner.h"
#include "planning/race_lines.h"
#include "race/faults.h"
#include "sim/vehicle_params.h"
#include "stack/agent.h"

namespace slipstream {

/// Which lines the planner chooses from.
enum class Strategy {
  kPaper,  ///< the three lanes and the optimized line (the winning entry)
  kLanes,  ///< the three lanes only
  /// Plans through the predicted traffic (planning/predictive_planner.h) on the tracked cars:
  /// perception runs lanes.method tracks with it (and the map's ground, when
  /// perception.ground_method is auto); the selector and nudge keys are unused.
  kPredictive,
};
inline constexpr EnumNames<Strategy, 3> kStrategyNames{{{Strategy::kPaper, "paper"},
                                                        {Strategy::kLanes, "lanes"},
                                                        {Strategy::kPredictive, "predictive"}}};

/// When perception's output reaches the planner.
struct LatencyConfig {
  double perception = 0.02;  ///< s after the scan (the paper's lane occupancy; 0.7: its clustering)
  /// True: each scan's measured compute time instead (then a race is not repeatable).
  bool measured = false;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("perception", perception);
    a.Visit("measured", measured);
  }
};

struct PlanningConfig {
  Strategy strategy = Strategy::kPaper;
  RaceLinesParams lines;
  PlannerParams planner;  ///< its keys (selector, nudge, publisher) sit beside strategy and lines

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("strategy", strategy, kStrategyNames);
    a.Visit("lines", lines);
    planner.Serialize(a);
  }
};

struct ControlConfig {
  ControllerKind controller = ControllerKind::kMpc;
  double rate = 50.0;  ///< Hz; the controller runs on odometry ticks at most this often
  MpcParams mpc;
  PurePursuitParams pure_pursuit;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("controller", controller, kControllerNames);
    a.Visit("rate", rate);
    a.Visit("mpc", mpc);
    a.Visit("pure_pursuit", pure_pursuit);
  }
};

struct LoggingConfig {
  McapCompression mcap_compression = McapCompression::kZstd;  ///< chunks of the MCAP log

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("mcap_compression", mcap_compression, kMcapCompressionNames);
  }
};

/// Everything a race takes besides the scenario: the sensor, the stack (perception, planning,
/// control, latency) and the logs. Its defaults are the paper's stack (`--preset paper`); every
/// key, its default, unit and range are in docs/config.md. A config file is read as a layer on
/// these defaults (race/config_loader.h), `race --print-config` writes every key.
struct RaceConfig {
  /// A label for the summary, the report and the sweep (the presets set theirs).
  std::string name = "paper";
  std::string lidar = "competition";  ///< the simulated LiDAR's preset (sim/lidar_config.h)
  LatencyConfig latency;
  /// perception.ground_method is auto here: RacePerception picks it by the strategy.
  PerceptionParams perception = [] {
    PerceptionParams p;
    p.ground_method = GroundMethod::kAuto;
    return p;
  }();
  PlanningConfig planning;
  ControlConfig control;
  DegradedModeParams degraded;  ///< what the stack does when an input fails
  FaultConfig faults;           ///< what is injected (all off by default)
  LoggingConfig logging;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("name", name);
    a.Visit("lidar", lidar);
    a.Visit("latency", latency);
    a.Visit("perception", perception);
    a.Visit("planning", planning);
    a.Visit("control", control);
    a.Visit("degraded", degraded);
    a.Visit("faults", faults);
    a.Visit("logging", logging);
  }
};

/// Empty when valid, else "PATH: RULE" for the first key that breaks its rule, with the key's
/// full path (planning.selector.pause_scans: must be 0..10000 scans).
std::string Validate(const RaceConfig& config);

/// The perception the race runs: the config's, with lanes.method tracks for the predictive
/// strategy and ground_method auto resolved — the map's ground for the predictive strategy (its
/// tracker; on seeds 1–100 at 0.7 s latency 98 clean races against 80 with the ray filter), the
/// paper's ray-ground filter for the others (the paper strategy with the map's ground: 50 against
/// 58; docs/experiments/predictive.md, "Ground for the tracks").
PerceptionParams RacePerception(const RaceConfig& config);

/// The stack's parameters for `vehicle`: the config's, with the car's geometry and limits (the
/// MPC's wheelbase, steering, speed governor, grip limits and dynamic model; pure pursuit's
/// wheelbase and steering) from the vehicle, and the fault config's cap on the QP's iterations.
StackParams StackParamsOf(const RaceConfig& config, const VehicleParams& vehicle);

/// "control.mpc.model=dynamic, planning.lines.grip_scale=0.9": the keys whose values differ
/// from RaceConfig's defaults, but for the name (empty: the paper's stack).
std::string DifferencesFromDefaults(const RaceConfig& config);

}  // namespace slipstream
