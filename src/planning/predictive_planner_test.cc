#include "planning/predictive_planner.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "planning/test_planning.h"

namespace slipstream {
namespace {

// The predictive planner on a stadium 10 m each side of its centerline, 800 m straights and
// 300 m turns (counter-clockwise: the inner lane, +5.15 m, is on the left; the lines reach the
// 48 m/s top speed from s ≈ 300 m to the first turn at 800 m), planning through scripted traffic:
// predicted cars at constant speed on constant offsets, as the tracker's prediction gives them.
class PredictivePlannerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    oval_ = fixtures::MakeOvalWithLines({.half_straight = 400.0, .radius = 300.0, .width = 10.0})
                .release();
    track_ = &oval_->track;
    lines_ = &oval_->lines;
  }
  static void TearDownTestSuite() { delete oval_; }

  static msgs::Odometry Car(double stamp, double s, double d, double speed) {
    return fixtures::CarOnTrack(*track_, stamp, s, d, speed);
  }

  // A car at (s, d) at `stamp` driving at v along its offset, predicted 6 s ahead.
  static PredictedObject Npc(std::uint32_t id, double stamp, double s, double d, double v) {
    PredictedObject o;
    o.id = id;
    o.time = stamp;
    o.s = s;
    o.d = d;
    o.v_s = v;
    o.box.length = 4.9;
    o.box.width = 1.9;
    for (int k = 1; k <= 60; ++k) {
      PredictedState p;
      p.time = stamp + 0.1 * k;
      p.s = std::fmod(s + v * 0.1 * k, track_->Length());
      p.d = d;
      p.v_s = v;
      o.path.push_back(p);
    }
    return o;
  }

  static double Lane(EgoLane line) {
    return lines_->layout.offsets[static_cast<std::size_t>(line)];
  }
  static double Optimized(const PredictivePlanner& p, double s) {
    return LineOffsetAt(p.table(), EgoLane::kOptimized, s).d;
  }

  static fixtures::OvalWithLines* oval_;
  static const Track* track_;
  static const RaceLines* lines_;
  PredictiveParams params_;
  TrajectoryPublisherParams publisher_;
};

// Every candidate of a decision, for a failure's message.
std::string Describe(const PredictiveDecision& d) {
  std::string out;
  for (std::size_t k = 0; k < d.candidates.size(); ++k) {
    const PlanCandidate& c = d.candidates[k];
    out +=
        fmt::format("\n{}{}: {} at {:.1f} s, progress {:.1f} m, clearance {:.2f} m, cost {:.3f}",
                    k == d.chosen ? "* " : "  ", CandidateName(c, LaneDecisionReason::kKeep),
                    NameOf(kRolloutViolationNames, c.rollout.violation), c.rollout.violation_time,
                    c.rollout.progress, c.rollout.min_clearance, c.cost);
  }
  return out;
}

fixtures::OvalWithLines* PredictivePlannerTest::oval_ = nullptr;
const Track* PredictivePlannerTest::track_ = nullptr;
const RaceLines* PredictivePlannerTest::lines_ = nullptr;

TEST_F(PredictivePlannerTest, OnAFreeTrackItTakesTheFastestLineAndKeepsIt) {
  // Weighing the lines' lap times over 500 m (not 150): the optimized line's gain over the outer
  // lane, 0.58 s, is then more than the switch penalty.
  params_.terminal_distance = 500.0;
  PredictivePlanner planner(*track_, *lines_, params_, publisher_);
  ASSERT_LT(lines_->paths[3].lap_time, lines_->paths[0].lap_time);
  const PredictiveDecision& first = planner.Decide({}, Car(1.0, 50.0, Lane(EgoLane::kOuter), 40.0));
  EXPECT_EQ(first.reason, LaneDecisionReason::kSwitch) << Describe(first);
  EXPECT_EQ(planner.plan().target, EgoLane::kOptimized);
  // Every candidate within the track limits passes the check.
  for (const PlanCandidate& c : first.candidates) {
    EXPECT_TRUE(c.rollout.feasible() || c.rollout.violation == RolloutViolation::kTrackLimit)
        << Describe(first);
  }
  // The same situation a scan later: no reason to change (the switch penalty).
  const PredictiveDecision& second =
      planner.Decide({}, Car(1.1, 54.0, Lane(EgoLane::kOuter), 40.0));
  EXPECT_EQ(second.reason, LaneDecisionReason::kKeep);
  EXPECT_EQ(planner.plan().target, EgoLane::kOptimized);
}

TEST_F(PredictivePlannerTest, TheTrajectoryIsThePlanFromWhereTheCarIs) {
  publisher_.points = 300;
  params_.terminal_distance = 500.0;  // to the optimized line, as above
  PredictivePlanner planner(*track_, *lines_, params_, publisher_);
  const msgs::Odometry car = Car(1.0, 50.0, Lane(EgoLane::kOuter), 40.0);
  planner.Decide({}, car);
  const msgs::Trajectory t = planner.Trajectory(car);
  ASSERT_EQ(t.points.size(), static_cast<std::size_t>(publisher_.points));
  // It starts beside the car (the plan starts where the car is) and its points are 1 m apart.
  EXPECT_NEAR(track_->ToFrenet({t.points[0].x, t.points[0].y}).d, Lane(EgoLane::kOuter), 0.01);
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    const double step =
        std::hypot(t.points[k].x - t.points[k - 1].x, t.points[k].y - t.points[k - 1].y);
    EXPECT_NEAR(step, 1.0, 0.01) << k;
    EXPECT_GT(t.points[k].speed, 0.0);
  }
  // Its end is on the optimized line once the transition is over.
  const LateralPlan& plan = planner.plan();
  const FrenetPoint end = track_->ToFrenet({t.points.back().x, t.points.back().y});
  ASSERT_FALSE(InTransition(plan, planner.table(), end.s));
  EXPECT_NEAR(end.d, Optimized(planner, end.s), 0.05);
}

TEST_F(PredictivePlannerTest, ACarOffItsPlanIsReplannedFromWhereItIsWithThePlansSlope) {
  PredictivePlanner planner(*track_, *lines_, params_, publisher_);
  planner.Decide({}, Car(1.0, 50.0, Lane(EgoLane::kCenter), 40.0));
  const double s = 54.0;
  const LateralSample old_plan = PlanOffsetAt(planner.plan(), planner.table(), s);
  // 3 m left of its plan (replan_error is 1 m), heading 0.25 rad further left.
  msgs::Odometry car = Car(1.1, s, old_plan.d + 3.0, 40.0);
  car.yaw += 0.25;
  planner.Decide({}, car);
  const double ego_s = track_->ToFrenet({car.x, car.y}).s;
  const LateralSample now = PlanOffsetAt(planner.plan(), planner.table(), ego_s);
  EXPECT_NEAR(now.d, old_plan.d + 3.0, 0.01);  // no step to where the old plan is
  // The old plan's slope there, not the car's tan(0.25) = 0.26 away from it.
  EXPECT_NEAR(now.d1, old_plan.d1, 0.01);
  EXPECT_LT(std::abs(now.d1), 0.05);
  // On the first cycle there is no plan: from the way the car is heading.
  PredictivePlanner fresh(*track_, *lines_, params_, publisher_);
  fresh.Decide({}, car);
  EXPECT_NEAR(PlanOffsetAt(fresh.plan(), fresh.table(), ego_s).d1, std::tan(0.25), 0.01);
}

TEST_F(PredictivePlannerTest, ASlowerCarAheadOnItsLineIsPassedInAnotherLine) {
  PredictivePlanner planner(*track_, *lines_, params_, publisher_);
  // Settle on the optimized line.
  planner.Decide({}, Car(1.0, 20.0, Optimized(planner, 20.0), 40.0));
  planner.Decide({}, Car(5.0, 300.0, Optimized(planner, 300.0), 46.0));
  ASSERT_EQ(planner.plan().target, EgoLane::kOptimized);
  for (double s = 300.0; s < 400.0; s += 10.0) {
    ASSERT_NEAR(PlanD(planner.plan(), planner.table(), s), Optimized(planner, s), 0.05) << s;
  }
  // A car 40 m ahead on the line at 30 m/s.
  const std::vector<PredictedObject> traffic{Npc(9, 5.1, 344.0, Optimized(planner, 344.0), 30.0)};
  const PredictiveDecision& d =
      planner.Decide(traffic, Car(5.1, 304.0, Optimized(planner, 304.0), 46.0));
  EXPECT_EQ(d.reason, LaneDecisionReason::kSwitch) << Describe(d);
  EXPECT_NE(planner.plan().target, EgoLane::kOptimized);
  const PlanCandidate& chosen = d.candidates[d.chosen];
  EXPECT_TRUE(chosen.rollout.feasible());
  // Following was possible (the kept plan is feasible) but slower over the horizon.
  EXPECT_TRUE(d.candidates[0].keep);
  EXPECT_GT(chosen.rollout.progress, d.candidates[0].rollout.progress + 10.0);
}

TEST_F(PredictivePlannerTest, WithEveryLineTakenItFollowsTheCarAhead) {
  PredictivePlanner planner(*track_, *lines_, params_, publisher_);
  planner.Decide({}, Car(1.0, 20.0, Optimized(planner, 20.0), 40.0));
  planner.Decide({}, Car(5.0, 300.0, Optimized(planner, 300.0), 46.0));
  // A wall of cars 35 m ahead at 30 m/s across the track.
  std::vector<PredictedObject> wall;
  std::uint32_t id = 1;
  for (double d = -8.0; d <= 8.0; d += 2.6) wall.push_back(Npc(id++, 5.1, 339.0, d, 30.0));
  const msgs::Odometry car = Car(5.1, 304.0, Optimized(planner, 304.0), 40.0);
  const PredictiveDecision& d = planner.Decide(wall, car);
  EXPECT_EQ(d.reason, LaneDecisionReason::kKeep) << Describe(d);
  EXPECT_EQ(planner.plan().target, EgoLane::kOptimized);
  EXPECT_TRUE(d.candidates[d.chosen].rollout.lead_present);
  // The trajectory brakes toward the lead's speed.
  const msgs::Trajectory t = planner.Trajectory(car);
  EXPECT_LT(t.points[40].speed, 36.0);
  EXPECT_GE(t.points[40].speed, 30.0);
}

TEST_F(PredictivePlannerTest, TheTrajectoryBrakesForACarMovingIntoItsLineAhead) {
  params_.switch_penalty = 100.0;  // it keeps its line: the published trajectory's gap keeping
  PredictivePlanner planner(*track_, *lines_, params_, publisher_);
  planner.Decide({}, Car(1.0, 20.0, Lane(EgoLane::kOuter), 40.0));
  planner.Decide({}, Car(5.0, 300.0, Lane(EgoLane::kOuter), 46.0));
  const double d_plan = PlanD(planner.plan(), planner.table(), 330.0);
  // 16 m ahead at 38 m/s, 5 m to the left of the plan, moving across onto it at 2.5 m/s.
  PredictedObject across = Npc(9, 5.1, 320.0, d_plan + 5.0, 38.0);
  across.lane_change = true;
  across.v_d = -2.5;
  for (PredictedState& p : across.path) {
    p.d = std::max(d_plan, across.d + across.v_d * (p.time - across.time));
  }
  PredictedObject stays = Npc(9, 5.1, 320.0, d_plan + 5.0, 38.0);
  const msgs::Odometry car = Car(5.1, 304.0, Lane(EgoLane::kOuter), 46.0);
  const auto first_speed = [&](const PredictedObject& o) {
    PredictivePlanner p = planner;
    const PredictiveDecision& decision = p.Decide({{o}}, car);
    EXPECT_EQ(decision.reason, LaneDecisionReason::kKeep) << Describe(decision);
    return p.Trajectory(car).points[20].speed;
  };
  // Not yet in the corridor (5 m beside it): only its prediction says it will be.
  EXPECT_LT(first_speed(across), first_speed(stays) - 3.0);
  EXPECT_NEAR(first_speed(stays), 48.0, 0.5);  // the line's speed: it is passed
}

TEST_F(PredictivePlannerTest, ItDoesNotCutInFrontOfACarCloseBehind) {
  PredictivePlanner planner(*track_, *lines_, params_, publisher_);
  // Just past a car in the center lane, both at the top speed, the ego in the outer lane: the
  // center and inner lanes are a cut-in 3 m in front of it.
  const double s = 300.0;
  const std::vector<PredictedObject> behind{Npc(4, 1.0, s - 8.0, Lane(EgoLane::kCenter), 47.0)};
  const PredictiveDecision& d = planner.Decide(behind, Car(1.0, s, Lane(EgoLane::kOuter), 47.0));
  for (const PlanCandidate& c : d.candidates) {
    if (c.plan.target == EgoLane::kCenter || c.plan.target == EgoLane::kInner) {
      EXPECT_EQ(c.rollout.violation, RolloutViolation::kCutIn) << Describe(d);
      EXPECT_EQ(c.rollout.object, 4u);
    }
  }
  EXPECT_TRUE(d.candidates[d.chosen].rollout.feasible());
  EXPECT_NE(planner.plan().target, EgoLane::kCenter);
  EXPECT_NE(planner.plan().target, EgoLane::kInner);
  // With the car 30 m back (25 m, 0.54 s) the same moves pass.
  PredictivePlanner clear(*track_, *lines_, params_, publisher_);
  const std::vector<PredictedObject> far{Npc(4, 1.0, s - 30.0, Lane(EgoLane::kCenter), 47.0)};
  const PredictiveDecision& e = clear.Decide(far, Car(1.0, s, Lane(EgoLane::kOuter), 47.0));
  for (const PlanCandidate& c : e.candidates) {
    EXPECT_TRUE(c.rollout.feasible() || c.rollout.violation == RolloutViolation::kTrackLimit)
        << Describe(e);
  }
}

// All candidates fail at once (a tie): the plan followed is the fallback.
TEST_F(PredictivePlannerTest, WhenNothingPassesTheCheckItFollowsItsPlan) {
  PredictivePlanner planner(*track_, *lines_, params_, publisher_);
  planner.Decide({}, Car(1.0, 20.0, Optimized(planner, 20.0), 40.0));
  planner.Decide({}, Car(5.0, 300.0, Optimized(planner, 300.0), 46.0));
  const LateralPlan before = planner.plan();
  // A car 7 m behind at 60 m/s on the ego's line: it arrives before any move is made.
  const std::vector<PredictedObject> late{Npc(2, 5.1, 297.0, Optimized(planner, 297.0), 60.0)};
  const PredictiveDecision& d =
      planner.Decide(late, Car(5.1, 304.0, Optimized(planner, 304.0), 46.0));
  EXPECT_EQ(d.feasible, 0);
  EXPECT_EQ(d.reason, LaneDecisionReason::kBlocked);
  EXPECT_EQ(CandidateName(d.candidates[d.chosen], d.reason), "follow");
  EXPECT_EQ(planner.plan().target, before.target);
  EXPECT_DOUBLE_EQ(planner.plan().s_start, before.s_start);
}

// None passes: the fallback is the candidate that fails latest, the plan followed on a tie.
TEST(PredictiveFallbackTest, WhenNothingPassesTheCandidateThatFailsLatestIsTaken) {
  std::vector<PlanCandidate> candidates(4);
  candidates[0].keep = true;
  const std::array<RolloutViolation, 4> why{RolloutViolation::kTrackLimit,
                                            RolloutViolation::kCollision,
                                            RolloutViolation::kOverspeed, RolloutViolation::kCutIn};
  const std::array<double, 4> when{0.6, 1.8, 0.3, 1.8};
  for (std::size_t k = 0; k < 4; ++k) {
    candidates[k].plan.target = EgoLane::kInner;
    candidates[k].plan.length = 100.0 + static_cast<double>(k);
    candidates[k].rollout.violation = why[k];
    candidates[k].rollout.violation_time = when[k];
  }
  EXPECT_EQ(LatestFailing(candidates), 1u);  // the first of the two at 1.8 s
  EXPECT_EQ(CandidateName(candidates[1], LaneDecisionReason::kBlocked), "follow inner 101 m");
  for (PlanCandidate& c : candidates) c.rollout.violation_time = 0.1;
  EXPECT_EQ(LatestFailing(candidates), 0u);
  EXPECT_EQ(CandidateName(candidates[0], LaneDecisionReason::kBlocked), "follow");
}

TEST_F(PredictivePlannerTest, ValidateNamesTheField) {
  PredictiveParams p;
  EXPECT_EQ(Validate(p), "");
  p.rollout.horizon = 0.0;
  EXPECT_EQ(Validate(p), "rollout.horizon: must be in (0, 30] s");
  p = {};
  p.long_transition_ratio = 0.5;
  EXPECT_EQ(Validate(p), "long_transition_ratio: must be in [1, 10]");
  p = {};
  p.tentative_range = -1.0;
  EXPECT_EQ(Validate(p), "tentative_range: must be in [0, 1000] m");
  p.tentative_range = NAN;
  EXPECT_EQ(Validate(p), "tentative_range: must be in [0, 1000] m");
}

}  // namespace
}  // namespace slipstream
