#pragma once

#include <string>

#include "common/enum_names.h"
#include "control/mpc.h"
#include "control/pure_pursuit.h"
#include "perception/pipeline.h"
#include "planning/planner.h"
#include "stack/degraded_mode.h"

namespace slipstream {

enum class ControllerKind { kMpc, kPurePursuit };
inline constexpr EnumNames<ControllerKind, 2> kControllerNames{
    {{ControllerKind::kMpc, "mpc"}, {ControllerKind::kPurePursuit, "pure-pursuit"}}};

/// Everything the stack is configured by (the lines it drives on are built before it, from
/// RaceLinesParams).
struct StackParams {
  PerceptionParams perception;
  PlannerParams planner;
  ControllerKind controller = ControllerKind::kMpc;
  MpcParams mpc;
  PurePursuitParams pure_pursuit;
  /// Perception's output reaches the planner this long after the scan, s. Negative: the measured
  /// compute time of each scan (then the race is no longer bit-for-bit repeatable). Default: the
  /// paper's ~20 ms.
  double perception_latency = 0.02;
  double control_rate = 50.0;  ///< Hz; the controller runs on odometry ticks at most this often
  DegradedModeParams degraded;
};

/// Empty when valid, else "FIELD: RULE" with the field's path (planner.selector.pause_scans: ...).
std::string Validate(const StackParams& params);

}  // namespace slipstream
