#include "planning/ego_lane.h"

namespace slipstream {

std::string ToString(EgoLane lane) {
  return lane == EgoLane::kOptimized ? "optimized" : ToString(static_cast<LaneId>(lane));
}

}  // namespace slipstream
