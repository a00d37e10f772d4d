#include "race/config_loader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/input_error.h"

namespace slipstream {
namespace {

// The InputError's message of `f()`, or "" when it did not throw.
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RaceConfigTest, TheDefaultsAreValidAndThePaperPresetIsThem) {
  EXPECT_EQ(Validate(RaceConfig{}), "");
  RaceConfigBuilder b;
  b.ApplyFile("builtin:paper");
  EXPECT_EQ(FormatRaceConfig(b.Finish()), FormatRaceConfig(RaceConfig{}));
  EXPECT_EQ(DifferencesFromDefaults(RaceConfig{}), "");
}

TEST(RaceConfigTest, TheSlipstreamPresetIsItsDifferences) {
  RaceConfigBuilder b;
  b.ApplyFile("builtin:slipstream");
  const RaceConfig c = b.Finish();
  EXPECT_EQ(c.name, "slipstream");
  EXPECT_EQ(DifferencesFromDefaults(c),
            "perception.map_ground.faces.min_step=0, perception.detector.min_points=3, "
            "perception.tracker.sparse_points=0, "
            "planning.strategy=predictive, "
            "planning.lines.speed_model=envelope, planning.lines.grip_scale=0.98, "
            "planning.nudge.enabled=true, control.mpc.model=dynamic, "
            "control.mpc.lateral_correction_accel=5, "
            "degraded.odometry_filter_gain=0.3");
  EXPECT_EQ(BuiltinConfigNames(), (std::vector<std::string>{"paper", "slipstream"}));
}

TEST(RaceConfigTest, PrintedConfigReadsBackBitForBit) {
  RaceConfig c;
  c.name = "mine";
  c.planning.lines.grip_scale = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  c.control.mpc.weights.lateral = 1.0 / 3.0;
  c.control.mpc.solver = MpcSolver::kUnconstrained;
  c.latency.measured = true;
  c.perception.lanes.method = LaneMethod::kFrenet;
  const std::string text = FormatRaceConfig(c);
  RaceConfigBuilder b;
  b.ApplyText(text, "c.yaml");
  const RaceConfig back = b.Finish();
  EXPECT_EQ(FormatRaceConfig(back), text);
  EXPECT_EQ(back.planning.lines.grip_scale, 0.1 + 0.2);
  EXPECT_EQ(back.control.mpc.weights.lateral, 1.0 / 3.0);
  EXPECT_EQ(back.control.mpc.solver, MpcSolver::kUnconstrained);
  EXPECT_TRUE(back.latency.measured);
}

TEST(RaceConfigTest, AFileIsALayerOnTheDefaultsNamedAfterItUnlessItSaysSo) {
  RaceConfigBuilder b;
  b.ApplyText("planning:\n  selector:\n    pause_scans: 20\n", "mine.yaml");
  const RaceConfig c = b.Finish();
  EXPECT_EQ(c.planning.planner.selector.pause_scans, 20);
  EXPECT_EQ(c.name, "mine.yaml");
  EXPECT_EQ(DifferencesFromDefaults(c), "planning.selector.pause_scans=20");
}

TEST(RaceConfigTest, SetChangesOneNestedKeyOrAWholeStruct) {
  RaceConfigBuilder b;
  b.ApplyFile("builtin:slipstream");
  b.ApplyAssignment("planning.selector.pause_scans=20", "--set");
  b.ApplyAssignment("control.mpc.model=kinematic", "--set");
  b.ApplyAssignment("control.mpc.weights={lateral: 2, heading: 3}", "--set");
  const RaceConfig c = b.Finish();
  EXPECT_EQ(c.planning.planner.selector.pause_scans, 20);
  EXPECT_EQ(c.control.mpc.vehicle_model, MpcModel::kKinematic);
  EXPECT_EQ(c.control.mpc.weights.lateral, 2.0);
  EXPECT_EQ(c.control.mpc.weights.heading, 3.0);
  EXPECT_EQ(c.control.mpc.weights.speed, PaperWeights().speed);  // the rest kept
  EXPECT_EQ(c.name, "slipstream");
}

TEST(RaceConfigTest, BadKeysTypesAndRangesAreOneLineNamingWhereAndThePath) {
  const auto text = [](const std::string& yaml) {
    return ErrorOf([&] {
      RaceConfigBuilder b;
      b.ApplyText(yaml, "c.yaml");
      b.Finish();
    });
  };
  EXPECT_EQ(text("planning:\n  selector:\n    pause: 3\n"),
            "c.yaml:3: unknown key 'planning.selector.pause' (allowed here: occupied_above, "
            "empty_at_most, pause_scans, clear_scans_for_optimized, optimized_gate, "
            "merge_max_lateral_accel)");
  EXPECT_EQ(text("planning:\n  pause_scans: 3\n"),
            "c.yaml:2: unknown key 'planning.pause_scans' (allowed here: strategy, lines, "
            "selector, nudge, publisher, predictive); did you mean planning.selector.pause_scans?");
  EXPECT_EQ(text("planning:\n  selector:\n    pause_scans: ten\n"),
            "c.yaml:3: planning.selector.pause_scans: must be an integer, got 'ten'");
  EXPECT_EQ(text("control:\n  rate: .nan\n"), "c.yaml:2: control.rate: must be finite, got '.nan'");
  EXPECT_EQ(text("planning:\n  nudge:\n    enabled: yes\n"),
            "c.yaml:3: planning.nudge.enabled: must be true or false, got 'yes'");
  EXPECT_EQ(text("planning:\n  strategy: fastest\n"),
            "c.yaml:2: planning.strategy: must be paper, lanes or predictive, got 'fastest'");
  EXPECT_EQ(text("planning:\n\n  selector:\n    pause_scans: -1\n"),
            "c.yaml:4: planning.selector.pause_scans: must be 0..10000 scans");
  EXPECT_EQ(text("lidar: kinect\n"),
            "c.yaml:1: lidar: must be one of competition, vlp32, os128, got 'kinect'");
  EXPECT_EQ(text("control: 3\n"), "c.yaml:1: control: must be a mapping of keys to values");
  EXPECT_EQ(text("- a\n- b\n"), "c.yaml:1: the config must be a mapping of keys to values");
  EXPECT_TRUE(text("planning: {selector: [}\n").starts_with("c.yaml:1: not valid YAML: "));
  const auto set = [](const std::string& assignment) {
    return ErrorOf([&] {
      RaceConfigBuilder b;
      b.ApplyAssignment(assignment, "--set");
      b.Finish();
    });
  };
  EXPECT_EQ(set("planning.lines.grip_scale=9"),
            "--set planning.lines.grip_scale=9: planning.lines.grip_scale: must be in (0, 1.5]");
  EXPECT_EQ(set("control.mpc.horizon=3.5"),
            "--set control.mpc.horizon=3.5: control.mpc.horizon: must be an integer, got '3.5'");
  EXPECT_EQ(set("control.mpc.steering_feedforward=envelope"),
            "--set control.mpc.steering_feedforward=envelope: control.mpc.steering_feedforward: "
            "envelope needs planning.lines.speed_model envelope (the car's envelope holds the "
            "steering table)");
  EXPECT_EQ(set("control.mpc.solvr=x"),
            "--set control.mpc.solvr=x: unknown key 'control.mpc.solvr' (allowed here: horizon, "
            "dt, weights, solver, model, min_acceleration, max_acceleration, use_grip_limits, "
            "lateral_correction_accel, input_delay, steering_feedforward, understeer_adaptation, "
            "max_understeer, qp)");
  EXPECT_EQ(set("grip_scale"),
            "--set 'grip_scale': expected PATH=VALUE (planning.selector.pause_scans=20)");
  EXPECT_EQ(set("control..rate=1"),
            "--set control..rate=1: 'control..rate' is not a key path (a.b.c)");
  EXPECT_EQ(set("control.rate="), "--set control.rate=: no value given");
  EXPECT_EQ(ErrorOf([] { RaceConfigBuilder().ApplyFile("builtin:fast"); }),
            "config 'builtin:fast': no such built-in config (built-in: paper, slipstream)");
  EXPECT_NE(ErrorOf([] { RaceConfigBuilder().ApplyFile("/nonexistent/c.yaml"); }), "");
}

TEST(RaceConfigTest, StackParamsTakeTheCarsLimitsFromTheVehicle) {
  RaceConfig c;
  c.planning.strategy = Strategy::kLanes;
  c.latency.measured = true;
  VehicleParams v;
  v.max_steering_angle = 0.2;
  const StackParams p = StackParamsOf(c, v);
  EXPECT_FALSE(p.planner.selector.use_optimized);
  EXPECT_LT(p.perception_latency, 0.0);
  EXPECT_EQ(p.mpc.max_steering, 0.2);
  EXPECT_EQ(p.pure_pursuit.max_steering, 0.2);
  EXPECT_EQ(p.pure_pursuit.wheelbase, v.Wheelbase());
  EXPECT_EQ(Validate(p), "");
}

// perception.ground_method auto is the map's ground for the predictive strategy and the paper's
// ray filter for the others; a method given is kept, and the pipeline is never handed auto.
TEST(RaceConfigTest, AutoGroundIsTheMapsForThePredictiveStrategyAndTheRayFilterOtherwise) {
  RaceConfig c;
  EXPECT_EQ(c.perception.ground_method, GroundMethod::kAuto);
  VehicleParams v;
  EXPECT_EQ(StackParamsOf(c, v).perception.ground_method, GroundMethod::kRay);
  c.planning.strategy = Strategy::kLanes;
  EXPECT_EQ(RacePerception(c).ground_method, GroundMethod::kRay);
  c.planning.strategy = Strategy::kPredictive;
  const StackParams p = StackParamsOf(c, v);
  EXPECT_EQ(p.perception.ground_method, GroundMethod::kMap);
  EXPECT_EQ(p.perception.lanes.method, LaneMethod::kTracks);
  EXPECT_EQ(Validate(p), "");
  c.perception.ground_method = GroundMethod::kRay;
  EXPECT_EQ(RacePerception(c).ground_method, GroundMethod::kRay);
  c.planning.strategy = Strategy::kPaper;
  c.perception.ground_method = GroundMethod::kMap;
  EXPECT_EQ(RacePerception(c).ground_method, GroundMethod::kMap);
  EXPECT_EQ(Validate(c), "");
  PerceptionParams unresolved;
  unresolved.ground_method = GroundMethod::kAuto;
  EXPECT_EQ(Validate(unresolved),
            "ground_method: auto is not a method the pipeline runs; give ray or map (a race picks "
            "one by its strategy)");
}

// docs/config.md documents every key: its table's first column lists exactly the loader's keys,
// in its order, and the second their defaults as `race --print-config` writes them.
TEST(RaceConfigTest, DocsConfigMdListsEveryKeyWithItsDefault) {
  std::ifstream in(SLIPSTREAM_SOURCE_DIR "/docs/config.md");
  ASSERT_TRUE(in) << "docs/config.md";
  std::stringstream text;
  text << in.rdbuf();
  // Rows "| `KEY` | `DEFAULT` | ...".
  std::vector<std::pair<std::string, std::string>> documented;
  std::string line;
  while (std::getline(text, line)) {
    if (!line.starts_with("| `")) continue;
    const std::size_t key_end = line.find("` | `", 3);
    if (key_end == std::string::npos) continue;
    const std::size_t value_end = line.find("` |", key_end + 5);
    if (value_end == std::string::npos) continue;
    documented.emplace_back(line.substr(3, key_end - 3),
                            line.substr(key_end + 5, value_end - key_end - 5));
  }
  std::vector<std::pair<std::string, std::string>> keys;
  for (const ConfigKey& k : ListConfigKeys(RaceConfig{})) keys.emplace_back(k.path, k.value);
  EXPECT_EQ(documented, keys);
}

}  // namespace
}  // namespace slipstream
