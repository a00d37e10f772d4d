#pragma once

#include <array>
#include <string>

#include "planning/ego_lane.h"

namespace slipstream {

/// The paper's lane-switch state machine (§III-C) with the winning code's numbers
/// (winning-entry-notes.md). Counts are the per-lane point counts of one scan, indexed by EgoLane
/// (outer, center, inner).
struct LaneSelectorParams {
  /// θ_o: a lane is occupied when its count is above this.
  int occupied_above = 6;
  /// θ_e: a lane is empty when its count is at most this, in this scan and the previous one.
  int empty_at_most = 2;
  /// Scans without another switch after each switch (the winning code: 10 ≈ 1 s; the paper: 10 s,
  /// i.e. 100 scans at 10 Hz).
  int pause_scans = 10;
  /// Back to the optimized line after this many consecutive scans with every lane empty.
  int clear_scans_for_optimized = 5;
  /// Not before this many seconds from the start (the winning code's gate: 25 s; 0 = none).
  double optimized_gate = 25.0;
  /// m/s²: the move onto the optimized line waits while the car corners harder than this (0: it
  /// does not, the paper's). In a turn at the limit the car has no grip left for the ramp over to
  /// a line metres inside it (docs/experiments/vehicle-envelope.md, "Steering from the envelope").
  double merge_max_lateral_accel = 0.0;
  /// Use the optimized line at all (false: lanes only).
  bool use_optimized = true;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("occupied_above", occupied_above);
    a.Visit("empty_at_most", empty_at_most);
    a.Visit("pause_scans", pause_scans);
    a.Visit("clear_scans_for_optimized", clear_scans_for_optimized);
    a.Visit("optimized_gate", optimized_gate);
    a.Visit("merge_max_lateral_accel", merge_max_lateral_accel);
    // use_optimized is the strategy's (planning.strategy), not a key of its own.
  }
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const LaneSelectorParams& params);

/// What the state machine remembers between scans.
struct LaneSelectorState {
  EgoLane lane = EgoLane::kOuter;  ///< selected: a lane or the optimized line
  int pause_left = 0;              ///< scans until the next switch is allowed
  int clear_scans = 0;             ///< consecutive scans with every lane empty
  int blocked_scans = 0;           ///< consecutive scans with the lane ahead taken and no way out
};

struct LaneSelectorInput {
  std::array<int, 3> counts{};           ///< this scan
  std::array<int, 3> previous_counts{};  ///< the scan before
  /// The lane nearest the ego (decides for it while on the optimized line).
  EgoLane nearest_lane = EgoLane::kCenter;
  double time = 0.0;  ///< s since the start
  /// From the lateral nudge (false without it, the paper's rules): the car that fills the
  /// effective lane's count is passed by shifting the path within the lane, so the lane is not
  /// left for it.
  bool passable = false;
  /// From the lateral nudge, per line (indexed by EgoLane): a car is so near that line that no
  /// shift within the track clears it — not a line to switch to, however empty its count, and
  /// for the selected line a reason to leave it (when it was so in the previous scan too: a stray
  /// return lasts one scan), however low the effective lane's count.
  std::array<bool, 4> no_room{};
  std::array<bool, 4> previous_no_room{};  ///< the scan before
  /// From the gap keeping, with the nudge (false without it): a slower car in the selected
  /// line's corridor holds the ego under the line's speed — the effective lane is left as if
  /// occupied, however few of that car's points fall in it (a car to one side of a lane).
  bool held_up = false;
  /// m/s², the car's now (odometry: speed × yaw rate), for merge_max_lateral_accel.
  double lateral_accel = 0.0;
};

enum class LaneDecisionReason {
  kKeep,         ///< nothing to do
  kPaused,       ///< a switch happened less than pause_scans ago
  kSwitch,       ///< the lane ahead was occupied and the target empty
  kToOptimized,  ///< every lane clear for long enough
  kBlocked,      ///< the lane ahead is occupied and no target is empty: brake and wait
};

struct LaneDecision {
  LaneSelectorState state;  ///< the next state (state.lane: the lane to follow now)
  LaneDecisionReason reason = LaneDecisionReason::kKeep;
  EgoLane effective = EgoLane::kOuter;  ///< the lane the rules applied to
  bool switched = false;
};

std::string ToString(LaneDecisionReason reason);

/// One scan of the state machine. With s the effective lane (the selected lane, or the nearest
/// lane while on the optimized line):
/// - if s is occupied (and not passable), the ego is held up, or the selected line is no_room in
///   this scan and the previous, switch to a target t
///   that is empty in this scan and the previous one (and not no_room) — first s itself when the
///   optimized line is no_room and s is neither occupied nor no_room; from
///   the center both sides are candidates (the emptier first), from a side lane the center first,
///   and the far side only while the center is not occupied; none empty: blocked;
/// - after a switch, no switch for pause_scans scans;
/// - after clear_scans_for_optimized scans with every lane empty (and past the gate), to the
///   optimized line (unless it is no_room).
LaneDecision SelectLane(const LaneSelectorState& state, const LaneSelectorInput& input,
                        const LaneSelectorParams& params);

}  // namespace slipstream
