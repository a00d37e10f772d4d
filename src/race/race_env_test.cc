#include "race/race_env.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.h"
#include "race/vector_env.h"
#include "sim/centerline_driver.h"
#include "sim/simulation.h"

namespace slipstream {
namespace {

// The test driver's command within the environment's action bounds.
RaceEnvAction Clamped(const msgs::ControlCommand& c, const RaceEnv& env) {
  return env.Clamp({c.acceleration, c.steering_angle});
}

// RunRace's driver with the same clamp.
class ClampedDriver : public EgoDriver {
 public:
  ClampedDriver(const RaceEnv& env)
      : env_(&env), inner_(env.track(), {}, env.scenario().vehicle.Wheelbase()) {}
  msgs::ControlCommand Drive(const msgs::Odometry& odometry) override {
    const RaceEnvAction a = Clamped(inner_.Drive(odometry), *env_);
    msgs::ControlCommand c;
    c.acceleration = a.acceleration;
    c.steering_angle = a.steering_angle;
    return c;
  }

 private:
  const RaceEnv* env_;
  CenterlineDriver inner_;
};

struct Episode {
  std::vector<double> rewards, x, npc_x;
  bool terminated = false, truncated = false;
  RaceScore score;
};

Episode Drive(RaceEnv& env, std::optional<std::uint64_t> seed, int max_steps = 1 << 30) {
  env.Reset(seed);
  CenterlineDriver driver(env.track(), {}, env.scenario().vehicle.Wheelbase());
  Episode e;
  while (!env.Done() && static_cast<int>(e.rewards.size()) < max_steps) {
    const RaceEnvStep step = env.Step(Clamped(driver.Drive(env.odometry()), env));
    e.rewards.push_back(step.reward);
    e.x.push_back(env.odometry().x);
    const World& world = env.simulation().world();
    if (world.NumNpcs() > 0) e.npc_x.push_back(world.NpcPoseOf(0).position.x);
    e.terminated = step.terminated;
    e.truncated = step.truncated;
  }
  e.score = env.Score();
  return e;
}

TEST(RaceEnv, AnEpisodeIsTheRaceRunRaceRuns) {
  RaceEnv env({});
  const Episode e = Drive(env, std::nullopt);
  ClampedDriver driver(env);
  const SimulationResult reference = RunRace(env.track(), env.scenario(), driver);
  EXPECT_TRUE(e.terminated);
  EXPECT_FALSE(e.truncated);
  EXPECT_EQ(e.score.time, reference.score.time);
  EXPECT_EQ(e.score.contacts, reference.score.contacts);
  // The rewards add up to the progress less the penalties at 40 m per second.
  double total = 0.0;
  for (double r : e.rewards) total += r;
  EXPECT_NEAR(
      total, env.progress() - 40.0 * (e.score.contact_penalty + e.score.track_limit_penalty), 1e-6);
}

TEST(RaceEnv, TheSameSeedGivesTheSameEpisodeAndAnotherAnother) {
  RaceEnvOptions options;
  options.scenario = "generated";
  RaceEnv env(options);
  const Episode a = Drive(env, 3, 400);
  const Episode b = Drive(env, 3, 400);
  const Episode c = Drive(env, 4, 400);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.npc_x, b.npc_x);
  EXPECT_NE(a.npc_x, c.npc_x);  // another scenario drawn
  // A reset without a seed takes the next one.
  env.Reset(10);
  env.Reset();
  EXPECT_EQ(env.seed(), 11u);
}

TEST(RaceEnv, ABadActionNamesItsFieldAndAppliesNothing) {
  RaceEnv env({});
  env.Reset();
  const double t = env.time();
  try {
    env.Step({std::nan(""), 0.0});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("action.acceleration = nan"), std::string::npos)
        << e.what();
  }
  try {
    env.Step({0.0, 0.5});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("action.steering_angle = 0.5: must be within [-0.279, "
                                         "0.279] rad"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(env.time(), t);
  EXPECT_NO_THROW(env.Step({1.0, 0.0}));
}

TEST(RaceEnv, StepBeforeResetAndPerceptionWithoutLidarAreErrors) {
  RaceEnv env({});
  EXPECT_THROW(env.Step({}), std::logic_error);
  RaceEnvOptions options;
  options.perception = true;
  EXPECT_THROW(RaceEnv{options}, InputError);
  options.scenario = "no-such-scenario";
  EXPECT_THROW(RaceEnv{options}, InputError);
}

TEST(RaceEnv, PerceptionCountsTheCarsAhead) {
  RaceEnvOptions options;
  options.lidar = "competition";
  options.perception = true;
  RaceEnv env(options);
  env.Reset();
  ASSERT_TRUE(env.lidar_new());
  EXPECT_GT(env.lidar().points.size(), 1000u);
  // On the grid the five NPCs are ahead: some lane has points.
  const auto counts = env.lane_counts();
  EXPECT_GT(counts[0] + counts[1] + counts[2], 0);
  int scans = 0;
  for (int i = 0; i < 50; ++i) {
    env.Step({2.0, 0.0});
    scans += env.lidar_new() ? 1 : 0;
  }
  EXPECT_EQ(scans, 10);  // 10 Hz at 50 Hz control
}

TEST(VectorRaceEnv, EachEnvironmentIsTheRaceEnvOfItsSeedWithAutoreset) {
  RaceEnvOptions options;
  options.scenario = "generated";
  options.no_npcs = true;  // short, contact-free laps: the autoreset comes at the finish
  VectorRaceEnv vec(2, options, 2);
  ASSERT_EQ(vec.threads(), 2);
  vec.Reset(5);
  std::vector<Episode> single(2);
  for (int i = 0; i < 2; ++i) {
    RaceEnvOptions each = options;
    each.seed_stride = 2;
    RaceEnv env(each);
    single[static_cast<std::size_t>(i)] = Drive(env, 5 + i);
  }
  std::vector<CenterlineDriver> drivers;
  for (int i = 0; i < 2; ++i) {
    drivers.emplace_back(vec.env(i).track(), CenterlineDriverParams{},
                         vec.env(i).scenario().vehicle.Wheelbase());
  }
  std::vector<Episode> got(2);
  std::vector<RaceEnvAction> actions(2);
  std::vector<RaceEnvStep> out(2);
  std::vector<std::uint8_t> reset(2);
  std::array<bool, 2> autoreset{};
  while (!autoreset[0] || !autoreset[1]) {
    for (int i = 0; i < 2; ++i) {
      actions[static_cast<std::size_t>(i)] =
          Clamped(drivers[static_cast<std::size_t>(i)].Drive(vec.env(i).odometry()), vec.env(i));
    }
    vec.Step(actions, out, reset);
    for (std::size_t i = 0; i < 2; ++i) {
      if (reset[i]) {
        autoreset[i] = true;
        EXPECT_EQ(vec.env(static_cast<int>(i)).seed(), 5 + i + 2);  // the next of its own
        EXPECT_EQ(out[i].reward, 0.0);
      }
      if (autoreset[i]) continue;
      got[i].rewards.push_back(out[i].reward);
      got[i].x.push_back(vec.env(static_cast<int>(i)).odometry().x);
      got[i].terminated = out[i].terminated;
    }
  }
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(got[i].terminated);
    EXPECT_EQ(got[i].rewards, single[i].rewards) << "env " << i;
    EXPECT_EQ(got[i].x, single[i].x) << "env " << i;
  }
  actions[1].steering_angle = 1.0;
  EXPECT_THROW(vec.Step(actions, out, reset), InputError);
}

}  // namespace
}  // namespace slipstream
