#pragma once

#include <string>

#include "track/lane.h"

namespace slipstream {

/// The line the planner has the ego follow: one of the three lanes or the optimized raceline, in
/// the winning code's numbering (the lanes keep their LaneId).
enum class EgoLane { kOuter = 0, kCenter = 1, kInner = 2, kOptimized = 3 };

/// "outer", "center", "inner", "optimized".
std::string ToString(EgoLane lane);

/// The lane a LaneId names, as a line to follow.
constexpr EgoLane ToEgoLane(LaneId lane) { return static_cast<EgoLane>(lane); }

/// The lane whose crop box perception uses while the ego follows `line`: the lane itself, the
/// center on the optimized line (the winning code's symmetric box, winning-entry-notes.md).
constexpr LaneId CropLane(EgoLane line) {
  return line == EgoLane::kOptimized ? LaneId::kCenter : static_cast<LaneId>(line);
}

}  // namespace slipstream
