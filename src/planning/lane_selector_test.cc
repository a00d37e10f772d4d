#include "planning/lane_selector.h"

#include <gtest/gtest.h>

namespace slipstream {
namespace {

constexpr EgoLane kOuter = EgoLane::kOuter, kCenter = EgoLane::kCenter, kInner = EgoLane::kInner,
                  kOptimized = EgoLane::kOptimized;

// Counts in lane order outer, center, inner; the previous scan the same unless given.
LaneSelectorInput Scan(std::array<int, 3> counts, std::array<int, 3> previous,
                       EgoLane nearest = kCenter, double time = 100.0) {
  LaneSelectorInput in;
  in.counts = counts;
  in.previous_counts = previous;
  in.nearest_lane = nearest;
  in.time = time;
  return in;
}
LaneSelectorInput Scan(std::array<int, 3> counts) { return Scan(counts, counts); }

LaneSelectorState In(EgoLane lane) {
  LaneSelectorState s;
  s.lane = lane;
  return s;
}

TEST(LaneSelectorTest, SwitchesOutOfAnOccupiedLaneIntoAnEmptyOne) {
  const LaneDecision d = SelectLane(In(kOuter), Scan({20, 0, 0}), {});
  EXPECT_TRUE(d.switched);
  EXPECT_EQ(d.reason, LaneDecisionReason::kSwitch);
  EXPECT_EQ(d.state.lane, kCenter);  // a side lane prefers the center
}

TEST(LaneSelectorTest, OccupiedMeansAboveThetaO) {
  // 6 points is not occupied (> 6 is), so nothing happens.
  EXPECT_FALSE(SelectLane(In(kOuter), Scan({6, 0, 0}), {}).switched);
  EXPECT_TRUE(SelectLane(In(kOuter), Scan({7, 0, 0}), {}).switched);
}

TEST(LaneSelectorTest, TargetMustBeEmptyInThisScanAndThePrevious) {
  // The center had 5 points in the previous scan: not empty (≤ 2) in both, so no switch to it;
  // the inner lane is across the center, which is not occupied, and empty in both: go there.
  LaneDecision d = SelectLane(In(kOuter), Scan({20, 0, 0}, {20, 5, 0}), {});
  EXPECT_EQ(d.state.lane, kInner);
  // Both the center and the inner had points last scan: blocked.
  d = SelectLane(In(kOuter), Scan({20, 0, 0}, {20, 5, 3}), {});
  EXPECT_FALSE(d.switched);
  EXPECT_EQ(d.reason, LaneDecisionReason::kBlocked);
  EXPECT_EQ(d.state.blocked_scans, 1);
}

TEST(LaneSelectorTest, FromTheCenterBothSidesAreCandidatesTheEmptierFirst) {
  EXPECT_EQ(SelectLane(In(kCenter), Scan({0, 20, 0}), {}).state.lane, kOuter);  // tie: outer
  EXPECT_EQ(SelectLane(In(kCenter), Scan({2, 20, 1}), {}).state.lane, kInner);
  EXPECT_EQ(SelectLane(In(kCenter), Scan({1, 20, 9}), {}).state.lane, kOuter);
}

TEST(LaneSelectorTest, CrossingTheCenterNeedsItNotOccupied) {
  // Outer taken, center occupied (> θ_o), inner empty: the far side is not allowed.
  const LaneDecision d = SelectLane(In(kOuter), Scan({20, 9, 0}), {});
  EXPECT_FALSE(d.switched);
  EXPECT_EQ(d.reason, LaneDecisionReason::kBlocked);
  // Center between the thresholds (not occupied, not empty): crossing it is allowed.
  EXPECT_EQ(SelectLane(In(kOuter), Scan({20, 4, 0}), {}).state.lane, kInner);
}

TEST(LaneSelectorTest, PausesAfterASwitch) {
  LaneSelectorParams p;
  p.pause_scans = 3;
  LaneDecision d = SelectLane(In(kOuter), Scan({20, 0, 0}), p);
  ASSERT_EQ(d.state.lane, kCenter);
  EXPECT_EQ(d.state.pause_left, 3);
  // The center is now occupied too, the inner empty: still no switch for three scans.
  for (int i = 0; i < 3; ++i) {
    d = SelectLane(d.state, Scan({20, 20, 0}), p);
    EXPECT_FALSE(d.switched) << i;
    EXPECT_EQ(d.reason, LaneDecisionReason::kPaused);
  }
  d = SelectLane(d.state, Scan({20, 20, 0}), p);
  EXPECT_TRUE(d.switched);
  EXPECT_EQ(d.state.lane, kInner);
}

TEST(LaneSelectorTest, ToTheOptimizedLineAfterConsecutiveClearScansAndTheGate) {
  LaneSelectorParams p;
  p.clear_scans_for_optimized = 5;
  p.optimized_gate = 25.0;
  LaneSelectorState s = In(kOuter);
  for (int i = 0; i < 4; ++i) {
    const LaneDecision d = SelectLane(s, Scan({0, 1, 2}, {0, 1, 2}, kCenter, 30.0), p);
    EXPECT_FALSE(d.switched) << i;
    s = d.state;
  }
  // One scan with points resets the count.
  s = SelectLane(s, Scan({0, 3, 0}, {0, 0, 0}, kCenter, 30.0), p).state;
  EXPECT_EQ(s.clear_scans, 0);
  for (int i = 0; i < 4; ++i) s = SelectLane(s, Scan({0, 0, 0}, {0, 0, 0}, kCenter, 30.0), p).state;
  const LaneDecision d = SelectLane(s, Scan({0, 0, 0}, {0, 0, 0}, kCenter, 30.0), p);
  EXPECT_TRUE(d.switched);
  EXPECT_EQ(d.reason, LaneDecisionReason::kToOptimized);
  EXPECT_EQ(d.state.lane, kOptimized);
  // Before the gate: never.
  LaneSelectorState early = In(kOuter);
  early.clear_scans = 100;
  EXPECT_FALSE(SelectLane(early, Scan({0, 0, 0}, {0, 0, 0}, kCenter, 10.0), p).switched);
  // Lanes only: never.
  p.use_optimized = false;
  EXPECT_FALSE(SelectLane(s, Scan({0, 0, 0}, {0, 0, 0}, kCenter, 30.0), p).switched);
}

TEST(LaneSelectorTest, TheMergeOntoTheOptimizedLineWaitsWhileTheCarCornersHard) {
  LaneSelectorParams p;
  p.merge_max_lateral_accel = 8.0;
  LaneSelectorState s = In(kOuter);
  s.clear_scans = 100;
  LaneSelectorInput in = Scan({0, 0, 0}, {0, 0, 0}, kOuter, 30.0);
  // A right turn at 12 m/s² (the sign does not matter): wait, and keep counting the clear scans.
  in.lateral_accel = -12.0;
  LaneDecision d = SelectLane(s, in, p);
  EXPECT_FALSE(d.switched);
  EXPECT_EQ(d.state.lane, kOuter);
  EXPECT_GE(d.state.clear_scans, 100);
  // At 8 m/s²: merge.
  in.lateral_accel = 8.0;
  d = SelectLane(d.state, in, p);
  EXPECT_TRUE(d.switched);
  EXPECT_EQ(d.reason, LaneDecisionReason::kToOptimized);
  // Off (0, the paper's): the turn does not matter.
  p.merge_max_lateral_accel = 0.0;
  in.lateral_accel = 30.0;
  EXPECT_TRUE(SelectLane(s, in, p).switched);
  // Out of range is an error naming the field.
  p.merge_max_lateral_accel = -1.0;
  EXPECT_NE(Validate(p).find("merge_max_lateral_accel"), std::string::npos);
}

TEST(LaneSelectorTest, OnTheOptimizedLineTheNearestLaneDecides) {
  // On the optimized line, nearest to the inner lane, which is occupied: leave toward the center.
  const LaneDecision d = SelectLane(In(kOptimized), Scan({0, 0, 20}, {0, 0, 20}, kInner), {});
  EXPECT_EQ(d.effective, kInner);
  EXPECT_TRUE(d.switched);
  EXPECT_EQ(d.state.lane, kCenter);
  // Occupied elsewhere only: stay on the optimized line.
  EXPECT_FALSE(SelectLane(In(kOptimized), Scan({20, 0, 0}, {20, 0, 0}, kInner), {}).switched);
}

TEST(LaneSelectorTest, APassableLaneIsKept) {
  // The nudge passes the car that fills the outer lane's count: no switch, not blocked.
  LaneSelectorInput in = Scan({20, 0, 0});
  in.passable = true;
  const LaneDecision d = SelectLane(In(kOuter), in, {});
  EXPECT_FALSE(d.switched);
  EXPECT_EQ(d.reason, LaneDecisionReason::kKeep);
  EXPECT_EQ(d.state.blocked_scans, 0);
}

TEST(LaneSelectorTest, HeldUpLeavesALaneItsCountCallsFree) {
  // A slower car to one side of the outer lane: 4 points in it (not occupied, and passable for
  // the nudge) but the gap keeping holds the ego under the lane's speed: to the empty center.
  LaneSelectorInput in = Scan({4, 0, 0});
  in.passable = true;
  EXPECT_FALSE(SelectLane(In(kOuter), in, {}).switched);
  in.held_up = true;
  LaneDecision d = SelectLane(In(kOuter), in, {});
  EXPECT_TRUE(d.switched);
  EXPECT_EQ(d.state.lane, kCenter);
  // Nowhere to go: blocked, and within the pause: paused.
  in.counts = in.previous_counts = {4, 9, 9};
  d = SelectLane(In(kOuter), in, {});
  EXPECT_EQ(d.reason, LaneDecisionReason::kBlocked);
  LaneSelectorState paused = In(kOuter);
  paused.pause_left = 3;
  d = SelectLane(paused, in, {});
  EXPECT_EQ(d.reason, LaneDecisionReason::kPaused);
  EXPECT_EQ(d.state.pause_left, 2);
}

TEST(LaneSelectorTest, ALineWithNoRoomIsNoTarget) {
  // The center is empty by its count but a car reaches into it beyond any shift: across to the
  // inner lane instead (the center is not occupied by count, so crossing it is allowed).
  LaneSelectorInput in = Scan({20, 0, 0});
  in.no_room[static_cast<std::size_t>(kCenter)] = true;
  LaneDecision d = SelectLane(In(kOuter), in, {});
  EXPECT_TRUE(d.switched);
  EXPECT_EQ(d.state.lane, kInner);
  // Neither: blocked.
  in.no_room[static_cast<std::size_t>(kInner)] = true;
  d = SelectLane(In(kOuter), in, {});
  EXPECT_FALSE(d.switched);
  EXPECT_EQ(d.reason, LaneDecisionReason::kBlocked);
  // All clear by count and past the gate, but the optimized line has no room: stay in the lane.
  LaneSelectorState s = In(kOuter);
  s.clear_scans = 10;
  LaneSelectorInput clear = Scan({0, 0, 0});
  EXPECT_TRUE(SelectLane(s, clear, {}).switched);
  clear.no_room[static_cast<std::size_t>(kOptimized)] = true;
  EXPECT_FALSE(SelectLane(s, clear, {}).switched);
}

TEST(LaneSelectorTest, ACarTheNudgeCannotPassIsLeftBelowThetaO) {
  // On the optimized line near the outer lane: a car between it and the track limit gives the
  // outer lane only 4 points, but no shift clears it: to the center.
  LaneSelectorInput in = Scan({4, 0, 0}, {4, 0, 0}, kOuter);
  in.no_room[static_cast<std::size_t>(kOptimized)] = true;
  in.no_room[static_cast<std::size_t>(kOuter)] = true;
  // One scan is not enough (a stray return of the ground lasts one).
  LaneDecision d = SelectLane(In(kOptimized), in, {});
  EXPECT_FALSE(d.switched);
  in.previous_no_room = in.no_room;
  d = SelectLane(In(kOptimized), in, {});
  EXPECT_TRUE(d.switched);
  EXPECT_EQ(d.state.lane, kCenter);
  // Where the outer lane itself has room (the line cuts toward the car, the lane does not), the
  // ego stays in the lane it is in: a step of a few metres instead of a lane across.
  in.no_room[static_cast<std::size_t>(kOuter)] = false;
  d = SelectLane(In(kOptimized), in, {});
  EXPECT_TRUE(d.switched);
  EXPECT_EQ(d.state.lane, kOuter);
  // Without the nudge's word the paper's rule keeps the line.
  EXPECT_FALSE(SelectLane(In(kOptimized), Scan({4, 0, 0}, {4, 0, 0}, kOuter), {}).switched);
}

TEST(LaneSelectorTest, ValidatesItsParameters) {
  LaneSelectorParams p;
  p.occupied_above = 1;
  EXPECT_EQ(Validate(p), "occupied_above: must be >= empty_at_most");
  EXPECT_EQ(Validate(LaneSelectorParams{}), "");
  EXPECT_EQ(ToString(LaneDecisionReason::kBlocked), "blocked");
}

}  // namespace
}  // namespace slipstream
