#include "planning/traffic_rollout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planning/test_line_table.h"

namespace slipstream {
namespace {

// Scripted traffic on a straight: cars at constant speed on constant offsets, and the ego on a
// plan, checked by the rules one at a time.
class RolloutTest : public ::testing::Test {
 protected:
  // The car's limits generous enough that max_accel and max_decel bind (the test of the tires'
  // limits sets its own), and the 5 s horizon the scripted situations' figures are worked out
  // over (the default is 7).
  RolloutTest() : table_(fixtures::StraightLineTable()) {
    params_.horizon = 5.0;
    table_.profile.friction = 3.0;
    table_.profile.drag_coefficient = 0.0;
    table_.profile.max_power = 1e7;
    table_.profile.max_drive_force = 1e5;
    table_.profile.max_brake_force = 1e5;
  }

  // A car at s0 (at the planning time) driving at v on offset d.
  ObjectTimeline Car(std::uint32_t id, double s0, double d, double v, double sigma = 0.0) const {
    ObjectTimeline t;
    t.id = id;
    const auto steps = static_cast<std::size_t>(std::floor(params_.horizon / params_.step)) + 1;
    for (std::size_t i = 0; i < steps; ++i) {
      t.s.push_back(std::fmod(s0 + v * static_cast<double>(i) * params_.step, table_.length));
      t.d.push_back(d);
      t.v_s.push_back(v);
      t.sigma_s.push_back(sigma);
      t.sigma_d.push_back(sigma);
    }
    return t;
  }

  LateralPlan OnLine(EgoLane line) const {
    LateralPlan plan;
    plan.target = line;
    return plan;
  }

  RolloutResult Run(const LateralPlan& plan, double s, double v,
                    const std::vector<ObjectTimeline>& cars) {
    return Rollout(plan, table_, {s, v, 0.0}, cars, params_, publisher_, scratch_);
  }

  LineTable table_;
  RolloutParams params_;
  TrajectoryPublisherParams publisher_;
  RolloutScratch scratch_;
};

TEST_F(RolloutTest, OnAFreeTrackTheCarSpeedsUpToItsLine) {
  const RolloutResult r = Run(OnLine(EgoLane::kOptimized), 100.0, 40.0, {});
  EXPECT_TRUE(r.feasible());
  // 40 → 48 m/s at 3 m/s² takes 2.67 s (117 m), then 2.33 s at 48 (112 m).
  EXPECT_NEAR(r.end_speed, 48.0, 1e-9);
  EXPECT_NEAR(r.progress, 117.3 + 112.0, 1.0);
  EXPECT_TRUE(std::isinf(r.min_clearance));
  EXPECT_FALSE(r.lead_present);
}

TEST_F(RolloutTest, ASlowerCarAheadInTheLineIsFollowedNotHit) {
  // 40 m ahead at 35 m/s, the ego at 44 in the outer lane.
  const RolloutResult r = Run(OnLine(EgoLane::kOuter), 100.0, 44.0, {Car(7, 140.0, -5.0, 35.0)});
  EXPECT_TRUE(r.feasible()) << NameOf(kRolloutViolationNames, r.violation);
  EXPECT_TRUE(r.lead_present);
  EXPECT_NEAR(r.lead_gap, 40.0 - 2.45, 1e-9);
  EXPECT_NEAR(r.lead_speed, 35.0, 1e-9);
  EXPECT_LT(r.end_speed, 38.0);
  EXPECT_GT(r.min_clearance, 3.0);  // it never came within the margins
}

TEST(IntoCorridorTest, EachStepGetsTheFirstStepFromItAtWhichTheCarIsInTheCorridor) {
  const LineTable table = fixtures::StraightLineTable();
  LateralPlan outer;  // d −5
  outer.target = EgoLane::kOuter;
  const std::vector<double> s{100, 110, 120, 130, 140, 150, 160};
  const std::vector<double> d{0, -1, -2, -3, -4, -3, 0};  // in within 2.4 m of −5: d < −2.6
  std::vector<int> next(s.size());
  IntoCorridorSteps(outer, table, s, d, 2.4, next);
  EXPECT_EQ(next, (std::vector<int>{3, 3, 3, 3, 4, 5, -1}));
  EXPECT_EQ(FirstIntoCorridor(outer, table, s, d, 2.4), 3);
  EXPECT_EQ(FirstIntoCorridor(outer, table, std::span(s).subspan(6), std::span(d).subspan(6), 2.4),
            -1);
  // Still ahead of the ego when it is in: 1 s from now the car is at 150 m.
  EXPECT_TRUE(AheadWhenItMovesIn(10, 150.0, 100.0, 40.0, 0.1, table.length));   // ego at 140
  EXPECT_FALSE(AheadWhenItMovesIn(10, 150.0, 100.0, 60.0, 0.1, table.length));  // at 160
  EXPECT_FALSE(AheadWhenItMovesIn(-1, 150.0, 100.0, 40.0, 0.1, table.length));
}

TEST_F(RolloutTest, ACarMovingIntoTheLineAheadIsFollowedFromWhenItStartsToMove) {
  // The ego at 47 m/s in the outer lane (d −5); a car 14 m ahead at 40 m/s in the center lane
  // (d 0) moving across into the outer one at 2.2 m/s (there after 2.3 s). Seed 36's contact at
  // 0.7 s of latency: followed only once it is in the corridor, the ego cannot brake in time.
  ObjectTimeline across = Car(3, 114.0, 0.0, 40.0);
  for (std::size_t i = 0; i < across.d.size(); ++i) {
    across.d[i] = std::max(-5.0, -2.2 * static_cast<double>(i) * params_.step);
  }
  const RolloutResult r = Run(OnLine(EgoLane::kOuter), 100.0, 47.0, {across});
  EXPECT_TRUE(r.feasible()) << NameOf(kRolloutViolationNames, r.violation) << " at "
                            << r.violation_time;
  EXPECT_TRUE(r.lead_present);
  EXPECT_NEAR(r.lead_speed, 40.0, 1e-9);
  // The same car staying in its lane is passed, not followed.
  const RolloutResult stays = Run(OnLine(EgoLane::kOuter), 100.0, 47.0, {Car(3, 114.0, 0.0, 40.0)});
  EXPECT_TRUE(stays.feasible());
  EXPECT_FALSE(stays.lead_present);
  // One that moves in slowly (1 m/s: in the corridor after 2.6 s), by when the ego is past it.
  ObjectTimeline late = Car(3, 104.0, 0.0, 30.0);
  for (std::size_t i = 0; i < late.d.size(); ++i) {
    late.d[i] = std::max(-5.0, -1.0 * static_cast<double>(i) * params_.step);
  }
  EXPECT_FALSE(Run(OnLine(EgoLane::kOuter), 100.0, 47.0, {late}).lead_present);
}

TEST_F(RolloutTest, TheCorridorIsWhereThePlanMeetsTheCarNotWhereTheEgoIsNow) {
  // The ego at s 100 in the outer lane (d −5) at 40 m/s, a car 40 m ahead in the same lane at 35:
  // it would come within 8 m of it in 6.4 s, past the 5 s horizon (the ego then at s 300).
  const double half_width = 2.4, catch_gap = 8.0;
  const LateralPlan stay = OnLine(EgoLane::kOuter);
  EXPECT_TRUE(InCorridor(stay, table_, 140.0, -5.0, 35.0, 40.0, 40.0, half_width, catch_gap, 5.0));
  // Pulling out to the center lane (d 0) over 120 m: there it is 5 m beside the car.
  const LateralPlan out =
      MakeTransition(table_, 100.0, {-5.0, 0.0, 0.0}, EgoLane::kCenter, 120.0, 0);
  EXPECT_FALSE(InCorridor(out, table_, 140.0, -5.0, 35.0, 40.0, 40.0, half_width, catch_gap, 5.0));
  // Moving in behind a car in the center lane from the outer one: it meets it there.
  EXPECT_TRUE(InCorridor(out, table_, 140.0, 0.0, 35.0, 40.0, 40.0, half_width, catch_gap, 5.0));
  // 25 m ahead at 30 m/s, the ego at 46: it is within 11.2 m of it after 0.86 s, 40 m into the
  // move and 1 m beside it — followed (and braked for while it pulls out) — though it would be
  // 3.4 m beside it by the time it drew level.
  EXPECT_TRUE(InCorridor(out, table_, 125.0, -5.0, 30.0, 25.0, 46.0, half_width, 11.2, 5.0));
  EXPECT_FALSE(InCorridor(out, table_, 125.0, -5.0, 30.0, 25.0, 46.0, half_width, 0.0, 5.0));
}

TEST_F(RolloutTest, PullingOutFromBehindACarPassesItInsteadOfQueueing) {
  // The same: a car 40 m ahead in the ego's lane, 5 m/s slower. Staying, the ego follows it.
  const std::vector<ObjectTimeline> ahead{Car(7, 140.0, -5.0, 35.0)};
  const RolloutResult stay = Run(OnLine(EgoLane::kOuter), 100.0, 40.0, ahead);
  ASSERT_TRUE(stay.feasible());
  EXPECT_TRUE(stay.lead_present);
  EXPECT_LT(stay.end_speed, 37.0);
  // Pulling out to the center lane it keeps accelerating past it, clear of the car's box (5 m
  // across less the widths: 3.1 m).
  const LateralPlan out =
      MakeTransition(table_, 100.0, {-5.0, 0.0, 0.0}, EgoLane::kCenter, 120.0, 0);
  const RolloutResult pass = Run(out, 100.0, 40.0, ahead);
  ASSERT_TRUE(pass.feasible()) << NameOf(kRolloutViolationNames, pass.violation);
  EXPECT_FALSE(pass.lead_present);
  EXPECT_GT(pass.end_speed, 44.0);
  EXPECT_GT(pass.progress, stay.progress + 20.0);
  EXPECT_GT(pass.min_clearance, 2.0);
  // Pulling out too late, 5 m behind it and closing at 10 m/s, is a collision, not a pass: the
  // check, not the gap keeping, refuses it.
  const std::vector<ObjectTimeline> close{Car(7, 110.0, -5.0, 30.0)};
  EXPECT_EQ(Run(out, 100.0, 40.0, close).violation, RolloutViolation::kCollision);
}

TEST_F(RolloutTest, ACarTooCloseToBrakeForIsACollision) {
  // Stopped 20 m ahead of the ego at 44 m/s: 161 m to stop at 6 m/s².
  const RolloutResult r = Run(OnLine(EgoLane::kOuter), 100.0, 44.0, {Car(3, 120.0, -5.0, 0.0)});
  EXPECT_EQ(r.violation, RolloutViolation::kCollision);
  EXPECT_EQ(r.object, 3u);
  EXPECT_LT(r.violation_time, 1.0);
}

TEST_F(RolloutTest, AFasterCarBehindInTheLineRunsIntoTheEgo) {
  // The NPCs do not brake: one 15 m behind at 48 m/s catches the ego held at 44 m/s.
  const RolloutResult r = Run(OnLine(EgoLane::kOuter), 100.0, 44.0, {Car(4, 85.0, -5.0, 48.0)});
  EXPECT_EQ(r.violation, RolloutViolation::kCollision);
  EXPECT_EQ(r.object, 4u);
  // The same car in the next lane passes by.
  EXPECT_TRUE(Run(OnLine(EgoLane::kOuter), 100.0, 44.0, {Car(4, 85.0, 0.0, 48.0)}).feasible());
}

TEST_F(RolloutTest, MovingInFrontOfACarCloserThanTheTimeGapIsACutIn) {
  // The ego moves from the center lane to the outer lane where a car runs 12 m behind at its
  // speed: 12 − 4.9 = 7.1 m is 0.16 s at 45 m/s, under the 0.4 s gap.
  const LateralPlan move =
      MakeTransition(table_, 100.0, {0.0, 0.0, 0.0}, EgoLane::kOuter, 120.0, 0);
  const RolloutResult near = Run(move, 100.0, 45.0, {Car(5, 88.0, -5.0, 45.0)});
  EXPECT_EQ(near.violation, RolloutViolation::kCutIn);
  EXPECT_EQ(near.object, 5u);
  // 30 m behind: 25.1 m is 0.56 s — a clean move.
  EXPECT_TRUE(Run(move, 100.0, 45.0, {Car(5, 70.0, -5.0, 45.0)}).feasible());
  // Already in the car's lane ahead of it, staying is no cut-in.
  EXPECT_TRUE(Run(OnLine(EgoLane::kOuter), 100.0, 45.0, {Car(5, 88.0, -5.0, 45.0)}).feasible());
}

TEST_F(RolloutTest, PassingAlongsideNeedsTheLateralMargin) {
  // A car on the ego's left at the same speed: 2.6 m apart leaves 0.7 m between the boxes.
  EXPECT_TRUE(Run(OnLine(EgoLane::kCenter), 100.0, 40.0, {Car(1, 100.0, 2.6, 40.0)}).feasible());
  // 2.3 m apart leaves 0.4 m, under the 0.5 m margin.
  const RolloutResult tight =
      Run(OnLine(EgoLane::kCenter), 100.0, 40.0, {Car(1, 100.0, 2.3, 40.0)});
  EXPECT_EQ(tight.violation, RolloutViolation::kCollision);
  // And the prediction's σ widens it: 2.6 m with σ 2 m (0.6 m of margin) is too close.
  EXPECT_FALSE(
      Run(OnLine(EgoLane::kCenter), 100.0, 40.0, {Car(1, 100.0, 2.6, 40.0, 2.0)}).feasible());
}

TEST_F(RolloutTest, TheLongitudinalMarginGrowsWithTheClosingSpeed) {
  // 7.3 m between centres (2.4 m between the boxes), the ego closing at 3 m/s and braking at its
  // 6 m/s²: it ends 6.5 m behind, outside the 6.4 m of boxes and margin — but while it closes
  // the margin is 0.3 s of closing speed more, and it is inside that.
  const std::vector<ObjectTimeline> ahead{Car(6, 107.3, -5.0, 42.0)};
  EXPECT_EQ(Run(OnLine(EgoLane::kOuter), 100.0, 45.0, ahead).violation,
            RolloutViolation::kCollision);
  params_.closing_time = 0.0;
  EXPECT_TRUE(Run(OnLine(EgoLane::kOuter), 100.0, 45.0, ahead).feasible());
}

TEST_F(RolloutTest, APlanBeyondTheTrackLimitsIsRejected) {
  fixtures::StraightTableSpec spec;
  spec.offsets[0] = -7.5;  // the outer lane's box reaches 8.45 m: beyond the 8 m limit
  LineTable narrow = fixtures::StraightLineTable(spec);
  narrow.profile = table_.profile;  // the grip to make the move (7.5 m in 100 m at 40 m/s)
  const LateralPlan move =
      MakeTransition(narrow, 100.0, {0.0, 0.0, 0.0}, EgoLane::kOuter, 100.0, 0);
  const RolloutResult r =
      Rollout(move, narrow, {100.0, 40.0, 0.0}, {}, params_, publisher_, scratch_);
  EXPECT_EQ(r.violation, RolloutViolation::kTrackLimit);
  EXPECT_GT(r.violation_time, 0.5);  // reached partway through the move
  const LateralPlan stay =
      MakeTransition(narrow, 100.0, {0.0, 0.0, 0.0}, EgoLane::kCenter, 100.0, 0);
  EXPECT_TRUE(
      Rollout(stay, narrow, {100.0, 40.0, 0.0}, {}, params_, publisher_, scratch_).feasible());
}

// A bend ahead whose grip speed is below the ego's, closer than the ego can brake for: the tires
// would saturate there (overspeed). With the room to brake, the same bend passes.
TEST(RolloutLimitsTest, ABendTheCarCannotSlowDownForInTimeIsOverspeed) {
  RolloutParams params;
  params.horizon = 5.0;  // the figures below are worked out over 5 s
  TrajectoryPublisherParams publisher;
  RolloutScratch scratch;
  LineTable table = fixtures::StraightLineTable();  // the simulator's μ = 0.5, with downforce
  // A 100 m radius from s = 400 to 500 m on the outer lane, its profile at the bend's grip speed.
  const auto from = static_cast<std::size_t>(400.0 / table.spacing);
  const auto to = static_cast<std::size_t>(500.0 / table.spacing);
  std::fill(table.line_curvature[0].begin() + from, table.line_curvature[0].begin() + to, 0.01);
  LateralPlan plan;
  plan.target = EgoLane::kOuter;
  const double grip = PlanGripSpeedAt(plan, table, 450.0);
  ASSERT_LT(grip, 35.0);
  std::fill(table.speed[0].begin() + from, table.speed[0].begin() + to, grip);
  const RolloutResult late =
      Rollout(plan, table, {370.0, 44.0, 0.0}, {}, params, publisher, scratch);
  EXPECT_EQ(late.violation, RolloutViolation::kOverspeed);
  EXPECT_LT(late.violation_time, 1.0);  // at the bend, 30 m ahead
  EXPECT_TRUE(Rollout(plan, table, {0.0, 44.0, 0.0}, {}, params, publisher, scratch).feasible());
  params.overspeed_margin = 20.0;
  EXPECT_TRUE(Rollout(plan, table, {370.0, 44.0, 0.0}, {}, params, publisher, scratch).feasible());
}

// In a turn at the limit the tires leave little for braking: a car ahead the ego stops behind on
// a straight is hit on a line that corners at its grip speed on a 300 m radius.
TEST(RolloutLimitsTest, CorneringAtTheLimitLeavesLittleBraking) {
  RolloutParams params;
  params.horizon = 5.0;  // the figures below are worked out over 5 s
  TrajectoryPublisherParams publisher;
  RolloutScratch scratch;
  LineTable table = fixtures::StraightLineTable();  // the simulator's μ = 0.5, with downforce
  LateralPlan plan;
  plan.target = EgoLane::kOuter;
  ObjectTimeline car;
  car.id = 1;
  for (int i = 0; i <= 50; ++i) {
    car.s.push_back(118.0 + 35.0 * 0.1 * i);
    car.d.push_back(-5.0);
    car.v_s.push_back(35.0);
    car.sigma_s.push_back(0.0);
    car.sigma_d.push_back(0.0);
  }
  const std::vector<ObjectTimeline> ahead{car};
  LineTable turning = table;
  std::fill(turning.line_curvature[0].begin(), turning.line_curvature[0].end(), 1.0 / 300.0);
  // At the limit in the turn: its grip speed, within the overspeed margin.
  const double v = PlanGripSpeedAt(plan, turning, 100.0) + 0.9 * params.overspeed_margin;
  ASSERT_GT(v, 40.0);
  EXPECT_TRUE(Rollout(plan, table, {100.0, v, 0.0}, ahead, params, publisher, scratch).feasible());
  const RolloutResult turn =
      Rollout(plan, turning, {100.0, v, 0.0}, ahead, params, publisher, scratch);
  EXPECT_EQ(turn.violation, RolloutViolation::kCollision);
}

// A transition's bend takes grip from braking as a turn does (the friction ellipse): the same
// drop in speed ahead is braked for more slowly on a lane change than on a straight lane.
TEST(RolloutLimitsTest, ALaneChangesBendLeavesLessBraking) {
  RolloutParams params;
  params.horizon = 5.0;  // the figures below are worked out over 5 s
  TrajectoryPublisherParams publisher;
  RolloutScratch scratch;
  LineTable table = fixtures::StraightLineTable();  // the simulator's μ = 0.5, with downforce
  // Both lanes at 34 m/s, slowing to 20 m/s from s = 175 m.
  for (std::size_t line : {0U, 1U}) {
    std::fill(table.speed[line].begin(), table.speed[line].end(), 34.0);
    std::fill(table.speed[line].begin() + static_cast<long>(175.0 / table.spacing),
              table.speed[line].end(), 20.0);
  }
  LateralPlan lane;
  lane.target = EgoLane::kCenter;
  // From the outer lane to the center one (5 m) over 80 m: at 34 m/s up to 5.2 m/s² sideways,
  // within the tires' grip but most of it.
  const LateralPlan change =
      MakeTransition(table, 100.0, {-5.0, 0.0, 0.0}, EgoLane::kCenter, 80.0, 1U);
  const RolloutResult straight =
      Rollout(lane, table, {100.0, 34.0, 0.0}, {}, params, publisher, scratch);
  const RolloutResult bending =
      Rollout(change, table, {100.0, 34.0, 0.0}, {}, params, publisher, scratch);
  ASSERT_TRUE(straight.feasible());
  ASSERT_TRUE(bending.feasible()) << NameOf(kRolloutViolationNames, bending.violation);
  EXPECT_GT(bending.progress, straight.progress + 1.0);
}

TEST(RolloutParamsTest, ValidateNamesTheField) {
  RolloutParams p;
  EXPECT_EQ(Validate(p), "");
  p.cut_in_time_gap = -1.0;
  EXPECT_EQ(Validate(p), "cut_in_time_gap: must be in [0, 10] s");
  p = {};
  p.step = 0.0;
  EXPECT_EQ(Validate(p), "step: must be in (0, horizon] s");
  p = {};
  p.overspeed_margin = NAN;
  EXPECT_EQ(Validate(p), "overspeed_margin: must be in [0, 100] m/s");
  p.overspeed_margin = -0.5;
  EXPECT_EQ(Validate(p), "overspeed_margin: must be in [0, 100] m/s");
}

}  // namespace
}  // namespace slipstream
