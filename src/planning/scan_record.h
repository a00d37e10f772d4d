#pragma once

#include <array>
#include <string>

#include "planning/ego_lane.h"
#include "planning/lane_selector.h"
#include "planning/lateral_nudge.h"

namespace slipstream {

/// One planning cycle, as logged: the scan it planned on and what it decided.
struct ScanRecord {
  double stamp = 0.0;         ///< the scan's time
  double delivered = 0.0;     ///< when the planner got it
  double compute_time = 0.0;  ///< s, perception wall time
  std::array<int, 3> counts{};
  EgoLane selected = EgoLane::kOuter;
  EgoLane effective = EgoLane::kOuter;
  LaneDecisionReason reason = LaneDecisionReason::kKeep;
  bool lead_present = false;
  double lead_gap = 0.0, lead_speed = 0.0;
  NudgeStatus nudge = NudgeStatus::kClear;
  double nudge_offset = 0.0;  ///< m, the path's shift to the left of the selected line
  /// The predictive strategy's choice ("keep", "inner 171 m", …; empty for the paper's rules)
  /// and how many of its candidates passed the space-time check, of how many.
  std::string candidate;
  int feasible = 0, candidates = 0;
};

}  // namespace slipstream
