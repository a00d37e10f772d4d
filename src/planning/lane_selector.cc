#include "planning/lane_selector.h"

#include <cmath>
#include <vector>

namespace slipstream {
namespace {

std::size_t Index(EgoLane lane) { return static_cast<std::size_t>(lane); }

}  // namespace

std::string Validate(const LaneSelectorParams& p) {
  if (p.empty_at_most < 0) return "empty_at_most: must be >= 0";
  if (p.occupied_above < p.empty_at_most) return "occupied_above: must be >= empty_at_most";
  if (p.pause_scans < 0 || p.pause_scans > 10000) return "pause_scans: must be 0..10000 scans";
  if (p.clear_scans_for_optimized < 1) return "clear_scans_for_optimized: must be >= 1";
  if (!(p.optimized_gate >= 0.0 && p.optimized_gate <= 3600.0)) {
    return "optimized_gate: must be in [0, 3600] s";
  }
  if (!(p.merge_max_lateral_accel >= 0.0 && p.merge_max_lateral_accel <= 100.0)) {
    return "merge_max_lateral_accel: must be in [0, 100] m/s²";
  }
  return {};
}

std::string ToString(LaneDecisionReason reason) {
  switch (reason) {
    case LaneDecisionReason::kKeep:
      return "keep";
    case LaneDecisionReason::kPaused:
      return "paused";
    case LaneDecisionReason::kSwitch:
      return "switch";
    case LaneDecisionReason::kToOptimized:
      return "to-optimized";
    case LaneDecisionReason::kBlocked:
      return "blocked";
  }
  return "?";
}

LaneDecision SelectLane(const LaneSelectorState& state, const LaneSelectorInput& in,
                        const LaneSelectorParams& p) {
  LaneDecision out;
  out.state = state;
  const EgoLane s = state.lane == EgoLane::kOptimized ? in.nearest_lane : state.lane;
  out.effective = s;
  const auto occupied = [&](EgoLane l) { return in.counts[Index(l)] > p.occupied_above; };
  const auto empty = [&](EgoLane l) {
    return in.counts[Index(l)] <= p.empty_at_most &&
           in.previous_counts[Index(l)] <= p.empty_at_most && !in.no_room[Index(l)];
  };
  bool all_clear = true;
  for (const int c : in.counts) all_clear = all_clear && c <= p.empty_at_most;
  out.state.clear_scans = all_clear ? state.clear_scans + 1 : 0;

  const auto switch_to = [&](EgoLane target, LaneDecisionReason reason) {
    out.state.lane = target;
    out.state.pause_left = p.pause_scans;
    out.state.blocked_scans = 0;
    out.switched = true;
    out.reason = reason;
  };

  // The nudge refines "occupied": a car it passes within the lane does not make the ego leave it,
  // and one it cannot pass, or one that holds the ego up, makes the ego leave even below θ_o (a
  // car between two lanes).
  const bool line_blocked = in.no_room[Index(state.lane)] && in.previous_no_room[Index(state.lane)];
  if ((occupied(s) && !in.passable) || line_blocked || in.held_up) {
    if (state.pause_left > 0) {
      out.state.pause_left = state.pause_left - 1;
      out.state.blocked_scans = state.blocked_scans + 1;
      out.reason = LaneDecisionReason::kPaused;
      return out;
    }
    std::vector<EgoLane> candidates;
    if (state.lane == EgoLane::kOptimized && !occupied(s) && !in.no_room[Index(s)]) {
      // The optimized line runs into a car the nudge cannot pass, the lane the ego is in does
      // not: that lane, a step of a few metres, before any lane across.
      candidates.push_back(s);
    }
    if (s == EgoLane::kCenter) {
      // Both sides; the emptier first.
      const bool inner_first =
          in.counts[Index(EgoLane::kInner)] < in.counts[Index(EgoLane::kOuter)];
      candidates = inner_first ? std::vector{EgoLane::kInner, EgoLane::kOuter}
                               : std::vector{EgoLane::kOuter, EgoLane::kInner};
    } else {
      candidates.push_back(EgoLane::kCenter);
      // Across the center only while it is not occupied.
      if (!occupied(EgoLane::kCenter)) {
        candidates.push_back(s == EgoLane::kOuter ? EgoLane::kInner : EgoLane::kOuter);
      }
    }
    for (const EgoLane t : candidates) {
      if (t == s || empty(t)) {
        switch_to(t, LaneDecisionReason::kSwitch);
        return out;
      }
    }
    out.state.blocked_scans = state.blocked_scans + 1;
    out.reason = LaneDecisionReason::kBlocked;
    return out;
  }
  out.state.blocked_scans = 0;
  if (state.pause_left > 0) {
    out.state.pause_left = state.pause_left - 1;
    out.reason = LaneDecisionReason::kPaused;
    return out;
  }
  if (p.use_optimized && state.lane != EgoLane::kOptimized &&
      out.state.clear_scans >= p.clear_scans_for_optimized && in.time >= p.optimized_gate &&
      !in.no_room[Index(EgoLane::kOptimized)] &&
      !(p.merge_max_lateral_accel > 0.0 &&
        std::abs(in.lateral_accel) > p.merge_max_lateral_accel)) {
    switch_to(EgoLane::kOptimized, LaneDecisionReason::kToOptimized);
  }
  return out;
}

}  // namespace slipstream
