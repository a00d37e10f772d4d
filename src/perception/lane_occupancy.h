#pragma once

#include <array>
#include <string>

namespace slipstream {

/// Hysteresis thresholds on a lane's point count (winning-entry-notes.md: occupied when the count
/// is > 6, empty when it is <= 2; the paper's θ_e = θ_o / 3 is occupied_above = 6, empty_at_most =
/// 2 as well). Between the two a lane keeps its previous state.
struct OccupancyParams {
  int occupied_above = 6;
  int empty_at_most = 2;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("occupied_above", occupied_above);
    a.Visit("empty_at_most", empty_at_most);
  }
};

std::string Validate(const OccupancyParams& params);

/// Per lane (indexed outer, center, inner as LaneId): this scan's counts, the previous scan's, and
/// the hysteresis decision.
struct LaneOccupancy {
  std::array<int, 3> counts{};
  std::array<int, 3> previous_counts{};
  std::array<bool, 3> occupied{};
};

/// The next occupancy from the last one and this scan's counts.
LaneOccupancy UpdateOccupancy(const LaneOccupancy& previous, const std::array<int, 3>& counts,
                              const OccupancyParams& params);

}  // namespace slipstream
