#include "perception/lane_occupancy.h"

#include <fmt/format.h>

namespace slipstream {

std::string Validate(const OccupancyParams& p) {
  if (p.empty_at_most < 0) return "empty_at_most: must be >= 0";
  if (p.occupied_above < p.empty_at_most) {
    return fmt::format("occupied_above: must be >= empty_at_most ({}), got {}", p.empty_at_most,
                       p.occupied_above);
  }
  return "";
}

LaneOccupancy UpdateOccupancy(const LaneOccupancy& previous, const std::array<int, 3>& counts,
                              const OccupancyParams& params) {
  LaneOccupancy next;
  next.counts = counts;
  next.previous_counts = previous.counts;
  for (std::size_t lane = 0; lane < 3; ++lane) {
    if (counts[lane] > params.occupied_above) {
      next.occupied[lane] = true;
    } else if (counts[lane] <= params.empty_at_most) {
      next.occupied[lane] = false;
    } else {
      next.occupied[lane] = previous.occupied[lane];
    }
  }
  return next;
}

}  // namespace slipstream
