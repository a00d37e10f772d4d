#include "sim/scenario_generator.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "sim/scenario.h"
#include "sim/world.h"
#include "track/builtin_tracks.h"

namespace slipstream {
namespace {

const Track& Ims() {
  static const Track track = LoadBuiltinImsTrack();
  return track;
}

TEST(ScenarioGenerator, SameSeedSameScenario) {
  const ScenarioSpec a = GenerateScenario(Ims(), 42);
  const ScenarioSpec b = GenerateScenario(Ims(), 42);
  ASSERT_EQ(a.npcs.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(a.npcs[i].route.speed_profile, b.npcs[i].route.speed_profile);
    EXPECT_EQ(a.npcs[i].route.lane_changes.size(), b.npcs[i].route.lane_changes.size());
    EXPECT_EQ(a.npcs[i].route.offset, b.npcs[i].route.offset);
  }
  const ScenarioSpec c = GenerateScenario(Ims(), 43);
  EXPECT_NE(a.npcs[0].route.speed_profile, c.npcs[0].route.speed_profile);
}

TEST(ScenarioGenerator, DrawsWithinTheDistribution) {
  const ScenarioDistribution dist;
  int speed_changes = 0, lane_changes = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const ScenarioSpec spec = GenerateScenario(Ims(), seed, dist);
    for (const NpcSpec& npc : spec.npcs) {
      const auto& profile = npc.route.speed_profile;
      EXPECT_EQ(profile.front().second, dist.start_speed);
      for (std::size_t i = 1; i < profile.size(); ++i) {
        EXPECT_GE(profile[i].second, dist.min_speed);
        EXPECT_LT(profile[i].second, dist.max_speed);
      }
      speed_changes += profile.size() > 2;
      lane_changes += !npc.route.lane_changes.empty();
      const double inside = npc.route.offset * Ims().InsideSign();
      EXPECT_TRUE(inside == dist.inner_offset || inside == dist.center_offset ||
                  inside == dist.outer_offset);
    }
  }
  // 300 NPCs. Drawn, half change speed and 40 % change lanes; the redraws that keep them apart
  // take some of each away (seeds 1-200: 46 % and 35 %).
  EXPECT_NEAR(speed_changes / 300.0, 0.46, 0.08);
  EXPECT_NEAR(lane_changes / 300.0, 0.35, 0.08);
}

LaneRouteSpec Constant(double start_s, double offset, double speed) {
  LaneRouteSpec route;
  route.start_s = start_s;
  route.offset = offset;
  route.speed_profile = {{0.0, speed}};
  route.laps = 0.5;
  return route;
}

TEST(ScenarioGenerator, FindsWhenAFasterCarBehindMeetsTheOneAhead) {
  // On the centerline, 20 m apart (centre to centre), 35 m/s behind 30 m/s: the 4.9 m cars grown
  // by half of the 1 m gap on each end meet when the centres are 5.9 m apart, after 14.1 / 5 s.
  ScenarioSpec spec;
  spec.npcs.resize(3);
  spec.npcs[0].route = Constant(520.0, 0.0, 30.0);
  spec.npcs[1].route = Constant(500.0, 0.0, 35.0);
  spec.npcs[2].route = Constant(500.0, 5.0, 40.0);  // beside, in another line: never meets
  const auto meeting = FirstNpcMeeting(Ims(), spec, 1.0, 60.0);
  ASSERT_TRUE(meeting.has_value());
  EXPECT_EQ(meeting->first, 0);
  EXPECT_EQ(meeting->second, 1);
  EXPECT_NEAR(meeting->time, 14.1 / 5.0, 0.05);
  // A horizon before that, or the rear car as slow as the front one: no meeting.
  EXPECT_FALSE(FirstNpcMeeting(Ims(), spec, 1.0, 2.5).has_value());
  spec.npcs[1].route = Constant(500.0, 0.0, 30.0);
  EXPECT_FALSE(FirstNpcMeeting(Ims(), spec, 1.0, 60.0).has_value());
}

TEST(ScenarioGenerator, TheSimulatorSeesNoNpcTouchAnother) {
  // The generated NPCs raced by the simulator itself (its 500 Hz steps, its contact test) for the
  // whole time limit; the ego stands in the infield, out of their way.
  const Track& track = Ims();
  Vec2 infield{0.0, 0.0};
  for (int i = 0; i < 100; ++i)
    infield = infield + track.ToMap(i * track.Length() / 100.0, 0.0) * 0.01;
  for (const std::uint64_t seed : {1u, 16u, 17u}) {
    const ScenarioSpec spec = GenerateScenario(track, seed);
    Scenario scenario;
    scenario.ego.position = infield;
    for (const NpcSpec& npc : spec.npcs) {
      scenario.npcs.push_back(
          {npc.name, MakeLaneRoute(track, npc.route, npc.name), 0.0, npc.length, npc.width});
    }
    World world(track, scenario);
    int npc_contacts = 0;
    for (int step = 0; step < 300 * 500; ++step) {
      for (const ContactEvent& e : world.Step(1.0 / 500.0)) npc_contacts += e.first > 0;
    }
    EXPECT_EQ(npc_contacts, 0) << "seed " << seed;
  }
}

TEST(ScenarioGenerator, SaysSoWhenNoFieldKeepsItsGap) {
  // Lines 4.5 m apart cannot keep 10 m between cars side by side on the grid.
  ScenarioDistribution dist;
  dist.min_npc_gap = 10.0;
  dist.max_draws = 3;
  try {
    GenerateScenario(Ims(), 5, dist);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "scenario generator: seed 5: no field in 3 draws kept its NPCs 10 m apart");
  }
}

}  // namespace
}  // namespace slipstream
