#include "planning/lateral_nudge.h"

#include <gtest/gtest.h>

#include <vector>

namespace slipstream {
namespace {

// The side of a car facing the path: three returns (min_points) at one lateral offset.
std::vector<PathPoint> Car(double ahead, double lateral) {
  return {{ahead, lateral}, {ahead + 1.0, lateral}, {ahead + 2.0, lateral}};
}
std::vector<PathPoint> Cars(std::initializer_list<std::pair<double, double>> cars) {
  std::vector<PathPoint> out;
  for (const auto& [ahead, lateral] : cars) {
    for (const PathPoint& p : Car(ahead, lateral)) out.push_back(p);
  }
  return out;
}

NudgeResult Nudge(const std::vector<PathPoint>& points, double previous = 0.0,
                  double room_right = -3.0, double room_left = 3.0,
                  const LateralNudgeParams& params = {}) {
  NudgeInput in;
  in.points = points;
  in.previous_offset = previous;
  in.room_right = room_right;
  in.room_left = room_left;
  return ComputeNudge(in, params);
}

TEST(LateralNudgeTest, NothingNearThePathIsNoShift) {
  // A car in the next lane (4.4 m to the left): its near side 3.4 m away, beyond the clearance.
  const NudgeResult r = Nudge({{20.0, 3.4}, {21.0, 3.5}, {22.0, 3.6}});
  EXPECT_EQ(r.status, NudgeStatus::kClear);
  EXPECT_EQ(r.offset, 0.0);
  EXPECT_EQ(r.points_in_range, 3);
  EXPECT_EQ(Nudge({}).status, NudgeStatus::kClear);
}

TEST(LateralNudgeTest, ACarReachingIntoTheLaneFromTheLeftShiftsThePathRight) {
  // The training race's npc5 between the outer and centre lanes: its right side 1.15 m left of
  // the outer lane. The path moves right until that side is 2 m (the clearance) away.
  const NudgeResult r = Nudge({{18.0, 1.15}, {19.0, 1.2}, {20.0, 1.3}});
  EXPECT_EQ(r.status, NudgeStatus::kShifted);
  EXPECT_NEAR(r.offset, 1.15 - 2.0, 1e-12);
}

TEST(LateralNudgeTest, ACarOnTheRightShiftsThePathLeft) {
  const NudgeResult r = Nudge(Cars({{10.0, -1.5}, {12.0, -1.0}}));
  EXPECT_EQ(r.status, NudgeStatus::kShifted);
  EXPECT_NEAR(r.offset, -1.0 + 2.0, 1e-12);
}

TEST(LateralNudgeTest, FewerThanMinPointsAreAStrayReturn) {
  // Two returns of the ground on the path: no shift; a third makes it a car.
  EXPECT_EQ(Nudge({{15.0, 0.5}, {16.0, 0.5}}).status, NudgeStatus::kClear);
  EXPECT_EQ(Nudge({{15.0, 0.5}, {16.0, 0.5}, {17.0, 0.5}}).status, NudgeStatus::kShifted);
}

TEST(LateralNudgeTest, PointsOutOfRangeAreIgnored) {
  const LateralNudgeParams p;
  const NudgeResult r = Nudge(Cars({{p.range_ahead + 1.0, 0.5}, {-p.range_behind - 3.0, 0.5}}));
  EXPECT_EQ(r.status, NudgeStatus::kClear);
  EXPECT_EQ(r.points_in_range, 0);
  // Beside the ego (a car being passed) it still counts.
  EXPECT_EQ(Nudge(Car(-3.0, 1.5)).status, NudgeStatus::kShifted);
}

TEST(LateralNudgeTest, ACarOnThePathNeedsMoreThanTheLargestShift) {
  // A car straight ahead: clearing it takes 2 m + its half width either way, beyond max_offset
  // (2 m): that is a lane change, not a nudge. The gap keeping brakes.
  const NudgeResult r = Nudge({{15.0, -0.8}, {15.0, 0.0}, {15.0, 0.8}});
  EXPECT_EQ(r.status, NudgeStatus::kNoRoom);
  EXPECT_EQ(r.offset, 0.0);
}

TEST(LateralNudgeTest, TheTrackLimitTakesAwayOneSide) {
  // A car reaching in from the left asks for 0.85 m to the right; only 0.5 m of track is left
  // there, and going left past the car (to 3.2 m) exceeds max_offset: no room.
  EXPECT_EQ(Nudge(Car(20.0, 1.15), 0.0, -0.5, 3.0).status, NudgeStatus::kNoRoom);
  // With the room on the right it shifts.
  EXPECT_NEAR(Nudge(Car(20.0, 1.15), 0.0, -1.0, 3.0).offset, -0.85, 1e-12);
}

TEST(LateralNudgeTest, OverlappingBandsMerge) {
  // Cars 0.9 m and 4.1 m left of the path and one 2.4 m right: the bands (−4.4, −0.4),
  // (−1.1, 2.9) and (2.1, 6.1) merge into one; no shift within 2 m clears them.
  EXPECT_EQ(Nudge(Cars({{20.0, 0.9}, {25.0, 4.1}, {30.0, -2.4}})).status, NudgeStatus::kNoRoom);
  // Without the right-hand car the path moves right of the merged band.
  const NudgeResult r = Nudge(Cars({{20.0, 0.9}, {25.0, 4.1}}));
  EXPECT_EQ(r.status, NudgeStatus::kShifted);
  EXPECT_NEAR(r.offset, 0.9 - 2.0, 1e-12);
}

TEST(LateralNudgeTest, KeepsTheSideItPassesOn) {
  const LateralNudgeParams wide{.max_offset = 3.0};
  // A point nearly on the path: right needs 1.9 m, left 2.1 m; from no shift, the nearer side...
  EXPECT_NEAR(Nudge(Car(10.0, 0.1), 0.0, -3.0, 3.0, wide).offset, -1.9, 1e-12);
  // ... but having started to the left it stays left.
  EXPECT_NEAR(Nudge(Car(10.0, 0.1), 0.4, -3.0, 3.0, wide).offset, 2.1, 1e-12);
  EXPECT_NEAR(Nudge(Car(10.0, -0.1), -0.4, -3.0, 3.0, wide).offset, -2.1, 1e-12);
  // A side that has become too far (beyond max_offset 2 m) is given up for the other.
  EXPECT_NEAR(Nudge(Car(10.0, -0.3), -0.5).offset, 1.7, 1e-12);
}

TEST(LateralNudgeTest, WithNoRoomTheSideTakenIsHeld) {
  // Passing on the right (previous shift −1 m), the car closes in beyond any shift: stay right,
  // as far as allowed, rather than steer back into it or cross its path.
  const std::vector<PathPoint> squeezed = Cars({{10.0, 0.5}, {12.0, -3.0}});
  EXPECT_EQ(Nudge(squeezed, -1.0).status, NudgeStatus::kNoRoom);
  EXPECT_NEAR(Nudge(squeezed, -1.0).offset, -2.0, 1e-12);        // max_offset
  EXPECT_NEAR(Nudge(squeezed, -1.0, -1.2).offset, -1.2, 1e-12);  // the track limit
  EXPECT_EQ(Nudge(squeezed, 0.0).offset, 0.0);
}

TEST(LateralNudgeTest, ACarRunningWideOfItsPathIsShiftedLess) {
  // The car runs 0.5 m right of its path: the car reaching in from the left (1.15 m) is 1.65 m
  // from the car, so the path moves right by 0.35 m only...
  NudgeInput in;
  const std::vector<PathPoint> points{{20.0, 1.15}, {21.0, 1.2}, {22.0, 1.3}};
  in.points = points;
  in.tracking_offset = -0.5;
  in.room_right = -3.0;
  in.room_left = 3.0;
  EXPECT_NEAR(ComputeNudge(in, {}).offset, -0.35, 1e-12);
  // ... and the room to the right limit counts from the car: 0.5 m of room from the path is none.
  in.room_right = -0.5;
  EXPECT_EQ(ComputeNudge(in, {}).status, NudgeStatus::kNoRoom);
}

TEST(LateralNudgeTest, ValidateNamesTheField) {
  EXPECT_EQ(Validate(LateralNudgeParams{}), "");
  EXPECT_EQ(Validate(LateralNudgeParams{.clearance = 0.0}), "clearance: must be in (0, 10] m");
  EXPECT_EQ(Validate(LateralNudgeParams{.lateral_rate = -1.0}), "lateral_rate: must be > 0 m/s");
  EXPECT_EQ(Validate(LateralNudgeParams{.max_offset = -0.1}), "max_offset: must be >= 0 m");
  EXPECT_EQ(Validate(LateralNudgeParams{.min_points = 0}), "min_points: must be >= 1");
  EXPECT_EQ(Validate(LateralNudgeParams{.lane_change_rate = -1.0}),
            "lane_change_rate: must be >= 0 m/s");
  EXPECT_EQ(Validate(LateralNudgeParams{.held_up_margin = -1.0}),
            "held_up_margin: must be >= 0 m/s");
}

}  // namespace
}  // namespace slipstream
