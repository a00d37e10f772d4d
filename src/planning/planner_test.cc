#include "planning/planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/test_planning.h"

namespace slipstream {
namespace {

// The planner on a stadium 10 m each side of its centerline (counter-clockwise: the inside, and
// the winning entry's inner lane at +5.15 m, is to the left), driven by scripted scans: what
// perception would have delivered, not a LiDAR.
class PlannerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    oval_ = fixtures::MakeOvalWithLines({.half_straight = 300.0, .radius = 100.0, .width = 10.0})
                .release();
    track_ = &oval_->track;
    lines_ = &oval_->lines;
  }
  static void TearDownTestSuite() { delete oval_; }

  // The car at (s, d) on the track, heading along it at `speed`.
  static msgs::Odometry Car(double stamp, double s, double d, double speed) {
    return fixtures::CarOnTrack(*track_, stamp, s, d, speed);
  }

  // A scan taken at `odometry` with these lane counts and nearest points ahead (LaneId order).
  static PerceivedScan Scan(const msgs::Odometry& odometry, std::array<int, 3> counts,
                            std::array<double, 3> nearest_ahead = {INFINITY, INFINITY, INFINITY}) {
    PerceivedScan scan;
    scan.stamp = odometry.stamp;
    scan.delivered = odometry.stamp + 0.02;
    scan.counts = counts;
    scan.nearest_ahead = nearest_ahead;
    scan.ego = {odometry.x, odometry.y, odometry.yaw};
    scan.ego_s = track_->ToFrenet({odometry.x, odometry.y}).s;
    return scan;
  }

  // A car's points (for the nudge) as a grid over [ahead0, ahead1] × [d0, d1] m of track,
  // `ahead` measured from the scan's ego along the straight.
  static void AddCar(PerceivedScan& scan, double ahead0, double ahead1, double d0, double d1) {
    for (double a = ahead0; a <= ahead1 + 1e-9; a += 0.5) {
      for (double d = d0; d <= d1 + 1e-9; d += 0.25) {
        scan.obstacles.push_back({a, {scan.ego_s + a, d}});
      }
    }
  }

  static PlannerParams WithNudge() {
    PlannerParams p;
    p.nudge.enabled = true;
    return p;
  }

  static double Lane(LaneId lane) { return lines_->layout.offsets[static_cast<std::size_t>(lane)]; }

  static fixtures::OvalWithLines* oval_;
  static const Track* track_;
  static const RaceLines* lines_;
};

fixtures::OvalWithLines* PlannerTest::oval_ = nullptr;
const Track* PlannerTest::track_ = nullptr;
const RaceLines* PlannerTest::lines_ = nullptr;

// planning.lines.raceline_objective = min-time: the optimized line is the minimum-time one, faster
// under its own (grip-scaled) profile than the lap-time blend's; the lanes are the same.
TEST_F(PlannerTest, TheMinTimeObjectiveGivesAFasterOptimizedLine) {
  RaceLinesParams params;
  params.raceline_objective = RacelineObjective::kMinTime;
  const RaceLines min_time = BuildRaceLines(*track_, SpeedProfileParams{}, 1.93, params);
  EXPECT_LT(min_time.paths[3].lap_time, lines_->paths[3].lap_time);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(min_time.paths[i].lap_time, lines_->paths[i].lap_time) << i;
  }
  EXPECT_GT(min_time.raceline_solve_time, 0.0);
}

TEST_F(PlannerTest, StartsInTheOuterLaneAndKeepsItWhileItIsFree) {
  Planner planner(*track_, *lines_, {});
  const msgs::Odometry car = Car(1.0, 50.0, Lane(LaneId::kOuter), 30.0);
  const ScanRecord r = planner.Plan(Scan(car, {1, 0, 0}), car);
  EXPECT_EQ(r.selected, EgoLane::kOuter);
  EXPECT_EQ(r.reason, LaneDecisionReason::kKeep);
  EXPECT_FALSE(r.lead_present);
}

TEST_F(PlannerTest, SwitchesOutOfAnOccupiedLaneAndPublishesTheNewOne) {
  Planner planner(*track_, *lines_, {});
  const msgs::Odometry car = Car(1.0, 50.0, Lane(LaneId::kOuter), 30.0);
  const ScanRecord r = planner.Plan(Scan(car, {20, 0, 0}), car);
  EXPECT_EQ(r.selected, EgoLane::kCenter);
  EXPECT_EQ(r.reason, LaneDecisionReason::kSwitch);
  // The trajectory is the center lane's, from beside the car.
  const msgs::Trajectory t = planner.Trajectory(Car(1.02, 50.5, Lane(LaneId::kOuter), 30.0));
  ASSERT_FALSE(t.points.empty());
  const FrenetPoint first = track_->ToFrenet({t.points[0].x, t.points[0].y});
  EXPECT_NEAR(first.d, Lane(LaneId::kCenter), 0.05);
}

TEST_F(PlannerTest, TheLeadIsTheNearestPointAheadAtTheEgosSpeedWhenFirstSeen) {
  Planner planner(*track_, *lines_, {});
  const msgs::Odometry car = Car(1.0, 50.0, Lane(LaneId::kOuter), 30.0);
  const ScanRecord r = planner.Plan(Scan(car, {4, 0, 0}, {35.0, INFINITY, INFINITY}), car);
  EXPECT_EQ(r.selected, EgoLane::kOuter);  // 4 points: not occupied
  EXPECT_TRUE(r.lead_present);
  EXPECT_DOUBLE_EQ(r.lead_gap, 35.0);
  EXPECT_DOUBLE_EQ(r.lead_speed, 30.0);
}

TEST_F(PlannerTest, EstimatesTheLeadsSpeedFromTheGapsChangeHalfwayEachScan) {
  Planner planner(*track_, *lines_, {});
  const msgs::Odometry a = Car(1.0, 50.0, Lane(LaneId::kOuter), 40.0);
  planner.Plan(Scan(a, {4, 0, 0}, {30.0, INFINITY, INFINITY}), a);
  const msgs::Odometry b = Car(1.1, 54.0, Lane(LaneId::kOuter), 40.0);
  const ScanRecord r = planner.Plan(Scan(b, {4, 0, 0}, {29.0, INFINITY, INFINITY}), b);
  // Measured 40 + (29 − 30) / 0.1 = 30 m/s; the estimate moves halfway from 40.
  EXPECT_NEAR(r.lead_speed, 35.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.lead_gap, 29.0);
  // A jump of the gap by 15 m or more is another car: its speed starts again at the ego's.
  const msgs::Odometry c = Car(1.2, 58.0, Lane(LaneId::kOuter), 40.0);
  EXPECT_DOUBLE_EQ(planner.Plan(Scan(c, {4, 0, 0}, {50.0, INFINITY, INFINITY}), c).lead_speed,
                   40.0);
}

TEST_F(PlannerTest, FollowsTheNearerOfTheLaneAheadAndTheLaneTheCarIsStillIn) {
  Planner planner(*track_, *lines_, {});
  const msgs::Odometry car = Car(1.0, 50.0, Lane(LaneId::kOuter), 30.0);
  planner.Plan(Scan(car, {20, 0, 0}), car);  // to the center lane
  ASSERT_EQ(planner.selected_line(), EgoLane::kCenter);
  // Still in the outer lane (the nearest to the car): its car at 18 m is the one to follow, not
  // the center lane's at 60 m.
  const msgs::Odometry next = Car(1.1, 53.0, Lane(LaneId::kOuter), 30.0);
  const ScanRecord r = planner.Plan(Scan(next, {20, 0, 0}, {18.0, 60.0, INFINITY}), next);
  EXPECT_EQ(r.reason, LaneDecisionReason::kPaused);
  EXPECT_DOUBLE_EQ(r.lead_gap, 18.0);
}

TEST_F(PlannerTest, TakesTheOptimizedLineAfterClearScansPastTheGate) {
  PlannerParams params;
  params.selector.optimized_gate = 25.0;
  Planner planner(*track_, *lines_, params);
  for (int k = 0; k < 5; ++k) {  // before the gate: clear scans do not count
    const msgs::Odometry car = Car(20.0 + 0.1 * k, 50.0 + 4 * k, Lane(LaneId::kOuter), 40.0);
    EXPECT_EQ(planner.Plan(Scan(car, {0, 0, 0}), car).selected, EgoLane::kOuter);
  }
  // Past it, the first scan: every lane has been clear for more than 5 scans.
  const msgs::Odometry past = Car(26.0, 80.0, Lane(LaneId::kOuter), 40.0);
  ScanRecord r = planner.Plan(Scan(past, {0, 0, 0}), past);
  EXPECT_EQ(r.selected, EgoLane::kOptimized);
  EXPECT_EQ(r.reason, LaneDecisionReason::kToOptimized);
  // Lanes only (the `lanes` strategy): never.
  params.selector.use_optimized = false;
  Planner lanes_only(*track_, *lines_, params);
  for (int k = 0; k < 10; ++k) {
    const msgs::Odometry car = Car(26.0 + 0.1 * k, 80.0 + 4 * k, Lane(LaneId::kOuter), 40.0);
    r = lanes_only.Plan(Scan(car, {0, 0, 0}), car);
  }
  EXPECT_EQ(r.selected, EgoLane::kOuter);
}

TEST_F(PlannerTest, TheTrajectoryKeepsTheGapToTheLeadMovedOnSinceTheScan) {
  Planner planner(*track_, *lines_, {});
  const msgs::Odometry a = Car(1.0, 50.0, Lane(LaneId::kOuter), 40.0);
  planner.Plan(Scan(a, {4, 0, 0}, {30.0, INFINITY, INFINITY}), a);
  const msgs::Odometry b = Car(1.1, 54.0, Lane(LaneId::kOuter), 40.0);
  planner.Plan(Scan(b, {4, 0, 0}, {29.0, INFINITY, INFINITY}), b);
  ASSERT_NEAR(planner.lead().speed, 35.0, 1e-9);
  // 0.5 s after the scan at 40 m/s behind a car at 35 m/s: 2.5 m closer, 26.5 m. The published
  // speeds fall from the ego's to the gap keeping's limit behind it, on the straight where the
  // line itself is faster.
  const msgs::Odometry now = Car(1.6, 74.0, Lane(LaneId::kOuter), 40.0);
  const msgs::Trajectory t = planner.Trajectory(now);
  const double limit = GapSpeedLimit({true, 26.5, 35.0}, planner.params().publisher);
  EXPECT_NEAR(limit, 33.5, 1e-9);
  EXPECT_NEAR(t.points.back().speed, limit, 1e-9);
  // Without a car ahead the same place is faster: the cap is the gap keeping's.
  Planner alone(*track_, *lines_, {});
  EXPECT_GT(alone.Trajectory(now).points.back().speed, limit + 1.0);
}

TEST_F(PlannerTest, TheNudgeShiftsThePathAwayFromACarReachingIntoTheLane) {
  Planner planner(*track_, *lines_, WithNudge());
  const double outer = Lane(LaneId::kOuter);
  const msgs::Odometry car = Car(1.0, 50.0, outer, 30.0);
  PerceivedScan scan = Scan(car, {4, 0, 0});
  AddCar(scan, 30.0, 34.5, outer + 1.0, outer + 2.9);  // a car a metre left of the line
  const ScanRecord r = planner.Plan(scan, car);
  EXPECT_EQ(r.selected, EgoLane::kOuter);
  EXPECT_EQ(r.nudge, NudgeStatus::kShifted);
  EXPECT_LT(r.nudge_offset, -0.9);  // to the right, clear of its points by the clearance
  EXPECT_GE(r.nudge_offset, -planner.params().nudge.max_offset);
}

TEST_F(PlannerTest, ACarThatHoldsTheEgoUpMakesItLeaveTheLane) {
  Planner planner(*track_, *lines_, WithNudge());
  const double outer = Lane(LaneId::kOuter);
  // A car right on the outer line, 20 m ahead, at 20 m/s, seen twice: too few of its points fall
  // in the lane's count to occupy it, but it holds the ego under the line's speed.
  ScanRecord r;
  for (int k = 0; k < 2; ++k) {
    const msgs::Odometry car = Car(1.0 + 0.1 * k, 50.0 + 4.0 * k, outer, 40.0);
    PerceivedScan scan = Scan(car, {2, 0, 0});
    const double gap = 20.0 - 2.0 * k;  // closing at 20 m/s
    AddCar(scan, gap, gap + 4.5, outer - 0.9, outer + 0.9);
    r = planner.Plan(scan, car);
  }
  EXPECT_EQ(r.selected, EgoLane::kCenter);
  EXPECT_EQ(r.reason, LaneDecisionReason::kSwitch);
}

TEST_F(PlannerTest, ALineWithNoRoomIsNoTarget) {
  const double outer = Lane(LaneId::kOuter), center = Lane(LaneId::kCenter);
  // A car on the outer line (too near it for a shift to pass) and one across the center line that
  // no shift of 2 m clears, twice.
  const auto run = [&](const PlannerParams& params) {
    Planner planner(*track_, *lines_, params);
    ScanRecord r;
    for (int k = 0; k < 2; ++k) {
      const msgs::Odometry car = Car(1.0 + 0.1 * k, 50.0 + 4.0 * k, outer, 30.0);
      PerceivedScan scan = Scan(car, {20, 0, 0});
      AddCar(scan, 20.0, 24.5, outer - 0.9, outer + 0.9);  // the car that fills the count
      AddCar(scan, 25.0, 29.5, center - 2.5, center + 2.5);
      r = planner.Plan(scan, car);
      if (r.reason == LaneDecisionReason::kSwitch) break;
    }
    return r;
  };
  // The paper's rules see an empty center lane count and take it; with the nudge, the inner lane.
  EXPECT_EQ(run({}).selected, EgoLane::kCenter);
  EXPECT_EQ(run(WithNudge()).selected, EgoLane::kInner);
}

TEST_F(PlannerTest, ANewLinesPathStartsAtTheCarAndRampsOver) {
  Planner planner(*track_, *lines_, WithNudge());
  const double outer = Lane(LaneId::kOuter), center = Lane(LaneId::kCenter);
  // The control step before the scan arrives, then the scan (a switch to the center), then the
  // next control step.
  planner.Trajectory(Car(0.98, 49.4, outer, 30.0));
  const msgs::Odometry car = Car(1.0, 50.0, outer, 30.0);
  ASSERT_EQ(planner.Plan(Scan(car, {20, 0, 0}), car).selected, EgoLane::kCenter);
  const msgs::Trajectory t = planner.Trajectory(car);
  ASSERT_GT(t.points.size(), 100u);
  // At the car: the outer lane's offset; 100 m on, at 3 m/s of lane change at 30 m/s, the
  // center's.
  EXPECT_NEAR(track_->ToFrenet({t.points[0].x, t.points[0].y}).d, outer, 0.2);
  EXPECT_NEAR(track_->ToFrenet({t.points[100].x, t.points[100].y}).d, center, 0.05);
  // Without the ramp (lane_change_rate 0) the path steps to the new line at once.
  PlannerParams step = WithNudge();
  step.nudge.lane_change_rate = 0.0;
  Planner stepping(*track_, *lines_, step);
  stepping.Trajectory(Car(0.98, 49.4, outer, 30.0));
  stepping.Plan(Scan(car, {20, 0, 0}), car);
  const msgs::Trajectory s = stepping.Trajectory(car);
  EXPECT_NEAR(track_->ToFrenet({s.points[0].x, s.points[0].y}).d, center, 0.05);
}

TEST(PlannerParamsTest, ValidateNamesTheFieldsPath) {
  PlannerParams p;
  EXPECT_EQ(Validate(p), "");
  p.selector.pause_scans = -1;
  EXPECT_TRUE(Validate(p).starts_with("selector.pause_scans: ")) << Validate(p);
  p = {};
  p.publisher.time_gap = -1.0;
  EXPECT_TRUE(Validate(p).starts_with("publisher.")) << Validate(p);
}

}  // namespace
}  // namespace slipstream
