#include "sim/world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/angles.h"
#include "sim/centerline_driver.h"
#include "sim/simulation.h"
#include "track/test_tracks.h"

namespace slipstream {
namespace {

Track Oval() { return fixtures::OvalTrack({}); }

Npc StraightNpc(double x0, double speed) {
  Npc npc;
  npc.name = "npc";
  for (double x = x0; x < 280; x += 1.0) {
    npc.path.points.push_back({x, -100});
    npc.path.speeds.push_back(speed);
  }
  FinishNpcPath(npc.path, "npc");
  return npc;
}

class ConstantDriver : public EgoDriver {
 public:
  ConstantDriver(double steer, double accel) : steer_(steer), accel_(accel) {}
  msgs::ControlCommand Drive(const msgs::Odometry&) override { return {0.0, steer_, accel_}; }

 private:
  double steer_, accel_;
};

Scenario BaseScenario() {
  Scenario s;
  s.name = "test";
  s.ego.position = {-200, -100};
  s.ego.yaw = 0.0;
  s.time_limit = 20.0;
  return s;
}

TEST(World, RearEndingAnNpcIsOneContactAndTheNpcDrivesOn) {
  const Track track = Oval();
  Scenario scenario = BaseScenario();
  scenario.ego.speed = 30.0;
  scenario.npcs.push_back(StraightNpc(-170, 15.0));  // 30 m ahead, half the speed
  ConstantDriver driver(0.0, 0.0);
  double min_gap = INFINITY;
  const StepObserver observer = [&](const World& world) {
    const auto contact = FindBoxContact(world.EgoBox(), world.NpcBox(0));
    if (contact) min_gap = std::min(min_gap, -contact->depth);
    EXPECT_FALSE(world.NpcStateAt(0).stopped);
  };
  RunOptions options;
  options.observer = observer;
  const SimulationResult result = RunRace(track, scenario, driver, options);
  EXPECT_EQ(result.score.contacts, 1);
  ASSERT_FALSE(result.contacts.empty());
  EXPECT_EQ(result.contacts[0].first, 0);
  // No interpenetration beyond one step's travel at the closing speed (15 m/s × 2 ms).
  EXPECT_GT(min_gap, -0.031);
}

// The ego and an NPC reach the crossing of a figure eight at the same moment on its two passes:
// their boxes overlap in the map plane, but one is on the bridge and one under it.
TEST(World, CarsOnTheTwoPassesOfABridgeDoNotTouch) {
  const Track track = fixtures::FigureEightTrack({});
  ASSERT_EQ(track.crossings().size(), 1u);
  const TrackCrossing& c = track.crossings()[0];
  Scenario scenario = BaseScenario();
  scenario.ego.position = track.ToMap(c.s_first - 30.0, 0.0);
  scenario.ego.yaw = track.Heading(c.s_first - 30.0);
  scenario.ego.speed = 20.0;
  scenario.time_limit = 3.0;
  Npc npc;
  npc.name = "npc";
  for (double s = c.s_second - 28.0; s < c.s_second + 200.0; s += 1.0) {
    npc.path.points.push_back(track.ToMap(s, 0.0));
    npc.path.speeds.push_back(20.0);
  }
  FinishNpcPath(npc.path, "npc");
  scenario.npcs.push_back(npc);
  ConstantDriver driver(0.0, 0.0);
  bool overlapped = false;
  RunOptions options;
  options.observer = [&](const World& world) {
    if (FindBoxContact(world.EgoBox(), world.NpcBox(0))) {
      overlapped = true;
      EXPECT_FALSE(track.SamePass(world.EgoTrackS(), world.NpcTrackS(0)));
    }
  };
  const SimulationResult result = RunRace(track, scenario, driver, options);
  EXPECT_TRUE(overlapped);  // the test means something: the footprints did cross
  EXPECT_EQ(result.score.contacts, 0);
}

TEST(World, NpcThatHitsTheEgoWithItsFrontStops) {
  const Track track = Oval();
  Scenario scenario = BaseScenario();
  scenario.npcs.push_back(StraightNpc(-230, 20.0));  // 30 m behind the standing ego
  ConstantDriver driver(0.0, -1.0);                  // brakes on, standing
  bool stopped = false;
  const StepObserver observer = [&](const World& world) {
    stopped = stopped || world.NpcStateAt(0).stopped;
  };
  RunOptions options;
  options.observer = observer;
  const SimulationResult result = RunRace(track, scenario, driver, options);
  EXPECT_TRUE(stopped);
  EXPECT_EQ(result.score.contacts, 1);
}

TEST(World, SteeringCommandArrivesAfterTheDelay) {
  const Track track = Oval();
  Scenario scenario = BaseScenario();
  scenario.ego.speed = 20.0;
  World world(track, scenario);
  world.SetCommand({0.0, 0.2, 0.0});
  double first_motion = -1.0;
  for (int i = 0; i < 100; ++i) {
    world.Step(0.002);
    if (first_motion < 0.0 && std::abs(world.Ego().steering) > 1e-9) first_motion = world.Time();
  }
  EXPECT_NEAR(first_motion, scenario.vehicle.steering_delay + 0.002, 1e-9);
  // Rate-limited: moving since t = delay, it has turned at most 0.58 rad/s × (0.2 s - delay).
  EXPECT_LE(world.Ego().steering,
            scenario.vehicle.max_steering_rate * (0.2 - scenario.vehicle.steering_delay) + 1e-9);
  EXPECT_GT(world.Ego().steering,
            0.9 * scenario.vehicle.max_steering_rate * (0.2 - scenario.vehicle.steering_delay));
}

TEST(World, SameScenarioSameRaceBitForBit) {
  const Track track = Oval();
  Scenario scenario = BaseScenario();
  scenario.npcs.push_back(StraightNpc(-150, 25.0));
  scenario.odometry_noise = {0.05, 0.002, 0.1};
  scenario.seed = 7;
  scenario.time_limit = 60.0;
  const auto run = [&] {
    CenterlineDriver driver(track, {}, scenario.vehicle.Wheelbase());
    return RunRace(track, scenario, driver);
  };
  const SimulationResult a = run();
  const SimulationResult b = run();
  EXPECT_EQ(a.score.time, b.score.time);
  EXPECT_EQ(a.score.distance, b.score.distance);
  EXPECT_EQ(a.score.peak_speed, b.score.peak_speed);
  scenario.seed = 8;
  const SimulationResult c = run();
  EXPECT_NE(a.score.distance, c.score.distance);  // the noise changed with the seed
}

TEST(World, CenterlineDriverLapsAnOvalWithoutPenalty) {
  const Track track = Oval();
  Scenario scenario = BaseScenario();
  scenario.time_limit = 120.0;
  // Flat 100 m turns: μ g = 4.9 m/s² plus downforce.
  CenterlineDriverParams params;
  params.lateral_accel = 4.5;
  CenterlineDriver driver(track, params, scenario.vehicle.Wheelbase());
  const SimulationResult result = RunRace(track, scenario, driver);
  EXPECT_TRUE(result.score.has_finished);
  EXPECT_EQ(result.score.contacts, 0);
  EXPECT_DOUBLE_EQ(result.score.track_limit_penalty, 0.0);
  EXPECT_GT(result.score.avg_speed, 20.0);  // measured 24.8 m/s from a standing start
}

}  // namespace
}  // namespace slipstream
