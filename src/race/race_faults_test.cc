// The stack under each injected fault (race/faults.h), raced through the simulator on the
// training race's first 25 s: it must never send a non-finite command, and must say what it did.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "io/scenario_yaml.h"
#include "race/race_config.h"
#include "race/race_runner.h"
#include "race/vehicle_limits.h"
#include "sim/lidar.h"

namespace slipstream {
namespace {

// Every command the agent sends, checked as it is sent.
class CommandWatch : public AgentObserver {
 public:
  void OnControl(const msgs::Odometry& odometry, const msgs::Trajectory&,
                 const msgs::ControlCommand& command, const ControlRecord&) override {
    ++commands;
    if (!std::isfinite(command.steering_angle) || !std::isfinite(command.acceleration)) {
      ++nonfinite;
    }
    if (odometry.stamp >= window_start && odometry.stamp < window_end) {
      max_acceleration_in_window = std::max(max_acceleration_in_window, command.acceleration);
    }
  }
  int commands = 0, nonfinite = 0;
  double window_start = 1e9, window_end = 1e9;
  double max_acceleration_in_window = -1e9;
};

class RaceFaultsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    loaded_ = new LoadedScenario(LoadScenario("aichallenge2021-train"));
    loaded_->scenario.time_limit = 25.0;
    const VehicleParams& vehicle = loaded_->scenario.vehicle;
    lines_ = new RaceLines(BuildRaceLines(loaded_->track, SpeedProfileParamsOf(vehicle),
                                          vehicle.width, RaceConfig{}.planning.lines));
    lidar_ = new LidarSimulator(loaded_->track, LidarPreset("competition"));
    baseline_ = new StackRun(Race(FaultConfig{}, nullptr));
  }
  static void TearDownTestSuite() {
    delete baseline_;
    delete lidar_;
    delete lines_;
    delete loaded_;
  }

  // A run and what it sent, the window of the watch (for OnControl's acceleration) given.
  struct Raced {
    StackRun run;
    CommandWatch watch;
  };
  static Raced RaceWith(const FaultConfig& faults, double window_start = 1e9,
                        double window_end = 1e9) {
    Raced r;
    r.watch.window_start = window_start;
    r.watch.window_end = window_end;
    r.run = Race(faults, &r.watch);
    ExpectNeverNonFinite(r);
    return r;
  }
  static void ExpectNeverNonFinite(const Raced& r) {
    EXPECT_GT(r.watch.commands, 1000);
    EXPECT_EQ(r.watch.nonfinite, 0);
  }

  static StackRun Race(const FaultConfig& faults, CommandWatch* watch) {
    RaceConfig config;
    config.faults = faults;
    StackRunHooks hooks;
    hooks.observer = watch;
    return RunStack(loaded_->track, loaded_->scenario, *lines_,
                    StackParamsOf(config, loaded_->scenario.vehicle), *lidar_, hooks, faults);
  }

  // The car raced on: at least `share` of the baseline's distance.
  static void ExpectDistanceShare(const StackRun& run, double share) {
    EXPECT_GE(run.result.score.distance, share * baseline_->result.score.distance);
  }

  static LoadedScenario* loaded_;
  static RaceLines* lines_;
  static LidarSimulator* lidar_;
  static StackRun* baseline_;
};

LoadedScenario* RaceFaultsTest::loaded_ = nullptr;
RaceLines* RaceFaultsTest::lines_ = nullptr;
LidarSimulator* RaceFaultsTest::lidar_ = nullptr;
StackRun* RaceFaultsTest::baseline_ = nullptr;

TEST_F(RaceFaultsTest, BaselineHasNoFaultsAndNothingToHandle) {
  EXPECT_GT(baseline_->result.score.distance, 500.0);
  EXPECT_EQ(baseline_->injected.scans_lost + baseline_->injected.odometry_lost, 0);
  const DegradedModeCounts& d = baseline_->degraded;
  EXPECT_EQ(d.late_scans_dropped + d.odometry_rejected + d.dead_reckoned_steps + d.coasting_steps +
                d.nonfinite_commands,
            0);
}

TEST_F(RaceFaultsTest, LidarDropout) {
  const auto [run, watch] = RaceWith({.lidar_dropout = 0.5});
  EXPECT_GT(run.injected.points_dropped, 100000);
  ExpectDistanceShare(run, 0.97);
}

TEST_F(RaceFaultsTest, ScanLossCoastsWithoutAPlan) {
  const auto [run, watch] = RaceWith({.scan_loss = 0.5});
  EXPECT_GT(run.injected.scans_lost, 80);
  EXPECT_GT(run.degraded.coasting_steps, 0);  // four scans in a row lost, a few times in 250
  ExpectDistanceShare(run, 0.95);
}

TEST_F(RaceFaultsTest, LatencySpikeLongerThanAScanIsDroppedAsOutOfOrder) {
  const auto [run, watch] = RaceWith({.latency_spike = 0.2, .latency_spike_probability = 0.3});
  EXPECT_GT(run.injected.scans_delayed, 30);
  // Dropped when a newer scan arrived first: unless the next two were late (or lost) too.
  EXPECT_LE(run.degraded.late_scans_dropped, run.injected.scans_delayed);
  EXPECT_GT(run.degraded.late_scans_dropped, run.injected.scans_delayed / 2);
  ExpectDistanceShare(run, 0.97);
}

TEST_F(RaceFaultsTest, ShortLatencySpikeIsPlacedWithThePoseOfItsStamp) {
  const auto [run, watch] = RaceWith({.latency_spike = 0.05, .latency_spike_probability = 0.3});
  EXPECT_GT(run.injected.scans_delayed, 30);
  EXPECT_EQ(run.degraded.late_scans_dropped, 0);
  EXPECT_EQ(run.lane_switches, baseline_->lane_switches);
  ExpectDistanceShare(run, 0.99);
}

TEST_F(RaceFaultsTest, OdometryNoise) {
  const auto [run, watch] = RaceWith({.odometry_noise = 0.3});
  ExpectDistanceShare(run, 0.9);
}

TEST_F(RaceFaultsTest, OdometryJumpsAreRejectedAndDeadReckonedOver) {
  const auto [run, watch] = RaceWith({.odometry_jump = 5.0, .odometry_jump_interval = 3.0});
  ASSERT_GT(run.injected.odometry_jumps, 3);
  // Each jump's 15 messages are outliers: dead-reckoned over, none believed.
  EXPECT_GE(run.degraded.odometry_rejected, 15 * run.injected.odometry_jumps);
  EXPECT_LE(run.degraded.odometry_rejected, 16 * run.injected.odometry_jumps);
  EXPECT_EQ(run.degraded.dead_reckoned_steps, run.degraded.odometry_rejected);
  ExpectDistanceShare(run, 0.95);  // coasting through each burst: 0.969 measured
}

TEST_F(RaceFaultsTest, OdometryLossDeadReckonsAndBrakes) {
  // After the timeout (0.05 s) the controller runs on the dead-reckoned pose, coasting, and after
  // 0.5 s braking.
  const auto [run, watch] =
      RaceWith({.odometry_loss = 2.0, .odometry_loss_earliest = 10.0, .odometry_loss_latest = 10.0},
               10.52, 12.0);
  EXPECT_EQ(run.injected.odometry_lost, 100);
  EXPECT_GE(run.degraded.dead_reckoned_steps, 95);
  EXPECT_LE(run.degraded.dead_reckoned_steps, 100);
  EXPECT_LE(watch.max_acceleration_in_window, DegradedModeParams{}.dead_reckoning_accel);
  EXPECT_EQ(run.degraded.odometry_rejected, 0);  // the pose it came back to was believed
  ExpectDistanceShare(run, 0.85);                // 1.5 s braking at 2 m/s²: 0.89 measured
}

TEST_F(RaceFaultsTest, QpIterationCapLeavesSolvesUnconvergedButClipped) {
  const auto [run, watch] = RaceWith({.qp_iteration_cap = 3});
  EXPECT_GT(run.qp_not_converged, watch.commands / 2);
  EXPECT_LE(run.mean_qp_iterations, 3.0);
  ExpectDistanceShare(run, 0.97);
}

TEST_F(RaceFaultsTest, ControllerNanIsNeverSent) {
  const auto [run, watch] = RaceWith({.controller_nan = 0.05});
  EXPECT_GT(run.injected.controller_nans, 20);
  EXPECT_EQ(run.degraded.nonfinite_commands, run.injected.controller_nans);
  ExpectDistanceShare(run, 0.97);
}

// What a bridge might hand the stack: odometry with NaN or infinite fields, or a NaN stamp, between
// good ones.
TEST_F(RaceFaultsTest, BrokenOdometryIsRejectedAndNeverSteers) {
  RaceConfig config;
  Agent agent(loaded_->track, *lines_, StackParamsOf(config, loaded_->scenario.vehicle));
  const EgoStart& start = loaded_->scenario.ego;
  msgs::Odometry good;
  good.x = start.position.x;
  good.y = start.position.y;
  good.yaw = start.yaw;
  good.linear_x = 30.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int sent = 0;
  for (int k = 0; k < 200; ++k) {
    msgs::Odometry o = good;
    o.stamp = 0.02 * k;
    o.x += 30.0 * o.stamp * std::cos(start.yaw);
    o.y += 30.0 * o.stamp * std::sin(start.yaw);
    if (k % 10 == 3) o.x = nan;
    if (k % 10 == 5) o.yaw = std::numeric_limits<double>::infinity();
    if (k % 10 == 7) o.linear_x = nan;
    if (k == 150) o.stamp = nan;
    const msgs::ControlCommand c = agent.OnOdometry(o);
    ASSERT_TRUE(std::isfinite(c.steering_angle) && std::isfinite(c.acceleration)) << "k " << k;
    ++sent;
  }
  EXPECT_EQ(sent, 200);
  EXPECT_EQ(agent.degraded().odometry_rejected, 3 * 20 + 1);  // and the NaN stamp
  EXPECT_EQ(agent.degraded().nonfinite_commands, 0);
}

// Records the pose the agent controlled from (its estimate).
class EstimateWatch : public AgentObserver {
 public:
  void OnControl(const msgs::Odometry& odometry, const msgs::Trajectory&,
                 const msgs::ControlCommand&, const ControlRecord&) override {
    estimates.push_back(odometry);
  }
  std::vector<msgs::Odometry> estimates;
};

// degraded.odometry_filter_gain: on a straight at constant speed with 0.3 m of position noise, the
// estimate's error is about sqrt(gain / (2 − gain)) of the noise's (0.42 at 0.3).
TEST_F(RaceFaultsTest, OdometryFilterShrinksTheNoise) {
  const auto rms_error = [&](double gain) {
    RaceConfig config;
    config.degraded.odometry_filter_gain = gain;
    Agent agent(loaded_->track, *lines_, StackParamsOf(config, loaded_->scenario.vehicle));
    EstimateWatch watch;
    agent.set_observer(&watch);
    FaultConfig noise;
    noise.odometry_noise = 0.3;
    FaultInjector faults(noise, 1);
    const EgoStart& start = loaded_->scenario.ego;
    for (int k = 0; k < 500; ++k) {
      msgs::Odometry truth;
      truth.stamp = 0.02 * k;
      truth.x = start.position.x + 20.0 * truth.stamp * std::cos(start.yaw);
      truth.y = start.position.y + 20.0 * truth.stamp * std::sin(start.yaw);
      truth.yaw = start.yaw;
      truth.linear_x = 20.0;
      agent.OnOdometry(*faults.Odometry(truth));
    }
    double sum = 0.0;
    int n = 0;
    for (const msgs::Odometry& e : watch.estimates) {
      if (e.stamp < 1.0) continue;  // past the filter's start
      const double dx = e.x - (start.position.x + 20.0 * e.stamp * std::cos(start.yaw));
      const double dy = e.y - (start.position.y + 20.0 * e.stamp * std::sin(start.yaw));
      sum += dx * dx + dy * dy;
      ++n;
    }
    return std::sqrt(sum / n / 2.0);  // per axis
  };
  const double raw = rms_error(1.0), filtered = rms_error(0.3);
  EXPECT_NEAR(raw, 0.3, 0.03);
  EXPECT_LT(filtered, 0.55 * raw);
  EXPECT_GT(filtered, 0.3 * raw);
}

TEST_F(RaceFaultsTest, SameSeedSameRaceBitForBit) {
  FaultConfig f;
  f.scan_loss = 0.3;
  f.odometry_noise = 0.2;
  f.controller_nan = 0.02;
  const StackRun a = Race(f, nullptr);
  const StackRun b = Race(f, nullptr);
  EXPECT_EQ(a.result.score.distance, b.result.score.distance);
  EXPECT_EQ(a.result.score.time, b.result.score.time);
  EXPECT_EQ(a.injected.scans_lost, b.injected.scans_lost);
  f.seed = 2;
  const StackRun c = Race(f, nullptr);
  EXPECT_NE(a.injected.scans_lost + 1000 * a.injected.controller_nans,
            c.injected.scans_lost + 1000 * c.injected.controller_nans);
}

}  // namespace
}  // namespace slipstream
