#include "sim/race_simulation.h"

#include <gtest/gtest.h>

#include "sim/centerline_driver.h"
#include "sim/simulation.h"
#include "track/test_tracks.h"

namespace slipstream {
namespace {

Scenario OvalScenario(const Track& track) {
  Scenario s;
  s.name = "oval";
  s.ego.position = track.ToMap(0.0, 0.0);
  s.ego.yaw = track.Heading(0.0);
  s.time_limit = 150.0;
  s.odometry_noise = {0.05, 0.001, 0.02};
  s.seed = 7;
  return s;
}

// Records what RunRace's driver saw, to compare with the stepped race.
class RecordingDriver : public EgoDriver {
 public:
  RecordingDriver(const Track& track, double wheelbase) : inner_(track, {}, wheelbase) {}
  msgs::ControlCommand Drive(const msgs::Odometry& odometry) override {
    stamps.push_back(odometry.stamp);
    xs.push_back(odometry.x);
    return inner_.Drive(odometry);
  }
  std::vector<double> stamps, xs;

 private:
  CenterlineDriver inner_;
};

TEST(RaceSimulation, SteppedByHandIsRunRaceBitForBit) {
  const Track track = fixtures::OvalTrack({});
  const Scenario scenario = OvalScenario(track);
  RecordingDriver called(track, scenario.vehicle.Wheelbase());
  const SimulationResult reference = RunRace(track, scenario, called);

  RaceSimulation sim(track, scenario);
  CenterlineDriver driver(track, {}, scenario.vehicle.Wheelbase());
  std::size_t ticks = 0;
  while (!sim.Done()) {
    ASSERT_LT(ticks, called.stamps.size());
    EXPECT_EQ(sim.odometry().stamp, called.stamps[ticks]);
    EXPECT_EQ(sim.odometry().x, called.xs[ticks]);
    sim.Advance(driver.Drive(sim.odometry()));
    ++ticks;
  }
  EXPECT_EQ(ticks, called.stamps.size());
  const RaceScore score = sim.Score();
  EXPECT_TRUE(score.has_finished);
  EXPECT_EQ(score.time, reference.score.time);
  EXPECT_EQ(score.distance, reference.score.distance);
  EXPECT_EQ(sim.world().Time(), reference.sim_time);
}

TEST(RaceSimulation, OneAdvanceIsOneOdometryPeriod) {
  const Track track = fixtures::OvalTrack({});
  Scenario scenario = OvalScenario(track);
  scenario.physics_rate = 500.0;
  scenario.odometry_rate = 50.0;
  RaceSimulation sim(track, scenario);
  EXPECT_EQ(sim.odometry().stamp, 0.0);
  sim.Advance({});
  EXPECT_EQ(sim.step(), 10);
  EXPECT_NEAR(sim.odometry().stamp, 0.02, 1e-12);
}

TEST(RaceSimulation, EndsAtTheTimeLimitAndAStopRequest) {
  const Track track = fixtures::OvalTrack({});
  Scenario scenario = OvalScenario(track);
  scenario.time_limit = 0.1;
  RaceSimulation sim(track, scenario);
  int ticks = 0;
  while (!sim.Done()) {
    sim.Advance({});
    ++ticks;
  }
  EXPECT_EQ(ticks, 5);
  EXPECT_FALSE(sim.Interrupted());
  EXPECT_FALSE(sim.Score().has_finished);

  scenario.time_limit = 60.0;
  RaceSimulationHooks hooks;
  int asked = 0;
  hooks.stop_requested = [&] { return ++asked > 25; };
  RaceSimulation stopped(track, scenario, hooks);
  while (!stopped.Done()) stopped.Advance({});
  EXPECT_TRUE(stopped.Interrupted());
  EXPECT_EQ(stopped.step(), 25);
}

}  // namespace
}  // namespace slipstream
