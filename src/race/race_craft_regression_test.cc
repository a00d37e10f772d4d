// Issue 20's race-craft failures, each a scenario file (data/scenarios/craft/) raced with the
// predictive strategy where it failed: the stack must now race it clean, and the setting it failed
// with must still fail it (or the scenario no longer tests anything).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/scenario_yaml.h"
#include "race/config_loader.h"
#include "race/race_runner.h"
#include "sim/lidar.h"

namespace slipstream {
namespace {

// The first `seconds` of `scenario` raced by the slipstream preset with the predictive strategy
// and the config assignments `sets`.
SimulationResult Race(const std::string& scenario, double seconds,
                      const std::vector<std::string>& sets) {
  LoadedScenario loaded = LoadScenario(scenario);
  loaded.scenario.time_limit = seconds;
  RaceConfigBuilder builder;
  builder.ApplyFile("builtin:slipstream");
  builder.ApplyAssignment("planning.strategy=predictive", "test");
  for (const std::string& set : sets) builder.ApplyAssignment(set, "test");
  const RaceConfig config = builder.Finish();
  const VehicleParams& vehicle = loaded.scenario.vehicle;
  const RaceLines lines = RaceLinesFor(loaded, config);
  LidarSimulator lidar(loaded.track, LidarPreset(config.lidar));
  return RunStack(loaded.track, loaded.scenario, lines, StackParamsOf(config, vehicle), lidar)
      .result;
}

// The ego's contacts in such a race.
int EgoContacts(const std::string& scenario, double seconds, const std::vector<std::string>& sets) {
  int contacts = 0;
  for (const ContactEvent& e : Race(scenario, seconds, sets).contacts) {
    contacts += e.first == 0 ? 1 : 0;
  }
  return contacts;
}

// Hidden car: npc1 on the optimized line at the exit of turn 2, seen late in the banked turn. The
// ray filter's tracks had it 7.9 m ahead and the ego hit it at 33.4 s (0.7 s latency, the 5 s
// rollout horizon of then; with 7 s the ego is elsewhere by then); on the map's ground (auto for
// this strategy) the race is clean.
TEST(RaceCraftRegression, ACarSeenLateInABankedTurnIsPassedCleanOnTheMapsGround) {
  const std::string scenario = SLIPSTREAM_SOURCE_DIR "/data/scenarios/craft/late-detection.yaml";
  EXPECT_EQ(EgoContacts(scenario, 35.0, {"latency.perception=0.7"}), 0);
  EXPECT_EQ(EgoContacts(scenario, 35.0,
                        {"latency.perception=0.7", "planning.predictive.rollout.horizon=5"}),
            0);
  EXPECT_GE(EgoContacts(scenario, 35.0,
                        {"latency.perception=0.7", "perception.ground_method=ray",
                         "planning.predictive.rollout.horizon=5"}),
            1);
}

// Track limit: in turn 1 behind a car at 33 m/s the ego moved between the inner lane and the
// optimized line, went 3.6 m/s sideways, and with the check off ran 2.9 s beyond the inner limit
// from 27.7 s (0.02 s latency). The check refuses a plan whose bend the car is too fast for
// (overspeed).
TEST(RaceCraftRegression, APlanTheCarIsTooFastToBendOntoIsRefused) {
  const std::string scenario = SLIPSTREAM_SOURCE_DIR "/data/scenarios/craft/turn-entry-slide.yaml";
  const std::vector<std::string> at{"latency.perception=0.02"};
  EXPECT_EQ(Race(scenario, 35.0, at).score.track_limit_penalty, 0.0);
  std::vector<std::string> unchecked = at;
  unchecked.push_back("planning.predictive.rollout.overspeed_margin=100");
  EXPECT_GT(Race(scenario, 35.0, unchecked).score.track_limit_penalty, 1.0);
}

// Lane change by the NPC: npc5 14 m ahead at 40 m/s moved across into the ego's lane (the ego at
// 47 m/s); followed only once it was in the ego's corridor, it was braked for 0.3 s before the
// contact at 59.2 s (0.7 s latency). Followed from when it starts across, the race is clean.
TEST(RaceCraftRegression, ACarChangingLanesIntoTheEgosIsFollowedFromWhenItStarts) {
  const std::string scenario = SLIPSTREAM_SOURCE_DIR "/data/scenarios/craft/npc-lane-change.yaml";
  EXPECT_EQ(EgoContacts(scenario, 61.0, {"latency.perception=0.7"}), 0);
  EXPECT_GE(
      EgoContacts(scenario, 61.0,
                  {"latency.perception=0.7", "planning.predictive.rollout.follow_moving_in=false"}),
      1);
}

// Hidden car, at the start: the blind-zone scenario starts the ego 15 m behind car A's tail,
// closing at 10 m/s and knowing nothing. With the defaults A's track is confirmed at its third
// detection (0.3 s), the gap keeping brakes too late and the ego touches A at 1.77 s (0.02 s
// latency). Planned around from its first detection (planning.predictive.tentative_range 30 m:
// not the default, seeds 1–200 raced no better with it: docs/experiments/predictive.md, Tried and
// not taken), the start is clean.
TEST(RaceCraftRegression, ACarInsideTheStoppingDistanceIsAvoidedFromItsFirstDetection) {
  EXPECT_EQ(EgoContacts("blind-zone", 4.0,
                        {"latency.perception=0.02", "planning.predictive.tentative_range=30"}),
            0);
  EXPECT_GE(EgoContacts("blind-zone", 4.0, {"latency.perception=0.02"}), 1);
}

}  // namespace
}  // namespace slipstream
