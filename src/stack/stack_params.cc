#include "stack/stack_params.h"

#include <cmath>

namespace slipstream {

std::string Validate(const StackParams& p) {
  if (std::string e = Validate(p.perception); !e.empty()) return "perception." + e;
  if (std::string e = Validate(p.planner); !e.empty()) return "planner." + e;
  if (p.planner.predictive.enabled && p.perception.lanes.method != LaneMethod::kTracks) {
    return "planner.predictive: plans on the tracked cars: needs perception.lanes.method tracks";
  }
  if (std::string e = Validate(p.mpc); !e.empty()) return "mpc." + e;
  if (std::string e = Validate(p.degraded); !e.empty()) return "degraded." + e;
  if (!std::isfinite(p.perception_latency) || p.perception_latency > 10.0) {
    return "perception_latency: must be <= 10 s (negative: measured)";
  }
  if (!(p.control_rate > 0.0 && p.control_rate <= 1000.0)) {
    return "control_rate: must be in (0, 1000] Hz";
  }
  return {};
}

}  // namespace slipstream
