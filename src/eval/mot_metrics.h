#pragma once

#include <cstdint>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "geometry/vec2.h"

namespace slipstream {

/// An object in one frame: a true car or a tracker's hypothesis, by id, in the map frame.
struct MotObject {
  std::int64_t id = 0;
  Vec2 position;
};

/// CLEAR MOT totals (Bernardin & Stiefelhagen 2008) with fragmentations (Li, Huang & Nevatia
/// 2009), as py-motmetrics counts them.
struct MotSummary {
  long long truths = 0;  ///< Σ_t g_t
  long long matches = 0, misses = 0, false_positives = 0, switches = 0, fragmentations = 0;
  double distance_sum = 0.0, squared_distance_sum = 0.0;  ///< m, m², over the matches
  /// 1 − (misses + false positives + switches) / truths (can go below 0); 0 without truths.
  double Mota() const;
  double Motp() const;          ///< m, the mean distance of the matches
  double PositionRmse() const;  ///< m
};

/// Frame-by-frame matching of hypotheses to truths: a pair matched in the last frame is kept
/// while both are present and within the gate; the rest are assigned by minimum total distance
/// within the gate (our Hungarian). A truth matched to another hypothesis than at its last match
/// is a switch; one matched again after frames present and unmatched is a fragmentation.
class MotAccumulator {
 public:
  explicit MotAccumulator(double gate) : gate_(gate) {}

  /// The matched pairs of this frame, as (truth index, hypothesis index).
  std::vector<std::pair<std::size_t, std::size_t>> Update(std::span<const MotObject> truths,
                                                          std::span<const MotObject> hypotheses);
  const MotSummary& summary() const { return summary_; }

 private:
  struct TruthState {
    std::int64_t last_hypothesis = -1;
    bool ever_matched = false;
    bool gap = false;  // present and unmatched since its last match
  };
  double gate_;
  MotSummary summary_;
  std::unordered_map<std::int64_t, TruthState> truths_;
};

}  // namespace slipstream
