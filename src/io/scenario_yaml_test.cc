#include "io/scenario_yaml.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "common/input_error.h"
#include "common/text_file.h"
#include "sim/scenario_generator.h"

namespace slipstream {
namespace {

std::string ParseError(const std::string& text) {
  try {
    ParseScenarioYaml(text, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// This process's own directory: ctest runs each test in a process of its own, two at a time.
std::filesystem::path TestDir() {
  return std::filesystem::temp_directory_path() /
         ("slipstream_scenario_test_" + std::to_string(::getpid()));
}

std::string LoadError(const std::string& text) {
  const auto dir = TestDir();
  std::filesystem::create_directories(dir);
  WriteTextFile((dir / "s.yaml").string(), text);
  std::string error;
  try {
    LoadScenario((dir / "s.yaml").string());
  } catch (const InputError& e) {
    error = e.what();
  }
  std::filesystem::remove_all(dir);
  return error;
}

TEST(ScenarioYaml, BuiltinTrainingScenario) {
  const LoadedScenario loaded = LoadScenario("aichallenge2021-train");
  EXPECT_EQ(loaded.scenario.name, "aichallenge2021-train");
  ASSERT_EQ(loaded.scenario.npcs.size(), 5u);
  EXPECT_EQ(loaded.scenario.npcs[0].name, "npc1");
  EXPECT_GT(loaded.scenario.npcs[2].path.points.size(), 3000u);
  EXPECT_DOUBLE_EQ(loaded.scenario.ego.position.x, -15.0);
  EXPECT_DOUBLE_EQ(loaded.scenario.ego.position.y, -6.0);
  EXPECT_NEAR(loaded.scenario.ego.yaw, 0.0, 0.02);  // along the front straight, +x
  EXPECT_DOUBLE_EQ(loaded.scenario.time_limit, 300.0);
  EXPECT_DOUBLE_EQ(loaded.scenario.vehicle.mass, 815.0);
  // The grid: npc1..3 about 16 m ahead of the ego, npc4..5 about 1.2 m.
  EXPECT_NEAR(loaded.scenario.npcs[0].path.points[0].x, 1.14, 0.01);
  EXPECT_NEAR(loaded.scenario.npcs[3].path.points[0].x, -13.8, 0.1);
}

TEST(ScenarioYaml, GeneratedScenarioRoundTrips) {
  const LoadedScenario train = LoadScenario("aichallenge2021-train");
  const ScenarioSpec spec = GenerateScenario(train.track, 5);
  const ScenarioSpec back = ParseScenarioYaml(FormatScenarioYaml(spec), "gen.yaml");
  ASSERT_EQ(back.npcs.size(), spec.npcs.size());
  for (std::size_t i = 0; i < spec.npcs.size(); ++i) {
    EXPECT_EQ(back.npcs[i].route.speed_profile, spec.npcs[i].route.speed_profile);
    EXPECT_DOUBLE_EQ(back.npcs[i].route.start_s, spec.npcs[i].route.start_s);
  }
  const LoadedScenario loaded = ResolveScenario(back, {false, "."}, "gen.yaml");
  EXPECT_EQ(loaded.scenario.npcs.size(), 5u);
}

TEST(ScenarioYaml, UnknownKeys) {
  EXPECT_EQ(ParseError("name: x\nego: {x: 0, y: 0}\nweather: rain\n"),
            "s.yaml:3: unknown key 'weather' (allowed here: name, map, track, map_origin, "
            "map_origin_offset, "
            "vehicle, ego, npcs, seed, time_limit, odometry, physics_rate, contact_penalty)");
  EXPECT_NE(ParseError("name: x\nego: {x: 0, y: 0, z: 1}\n").find("unknown key 'ego.z'"),
            std::string::npos);
}

// A flow mapping in a file with CRLF line ends keeps the \r in the value (the scenario fuzz target
// found it: fuzz/regressions/scenario_yaml/).
TEST(ScenarioYaml, AControlCharacterInAPathIsRefused) {
  EXPECT_EQ(ParseError("name: x\r\nego: {x: 0, y: 0}\r\nnpcs:\r\n  - {name: a, csv: a.csv\r}\r\n"),
            "s.yaml:4: npcs[0].csv: must not contain control characters (a carriage return from a "
            "Windows line ending?), got 'a.csv\\x0d'");
}

TEST(ScenarioYaml, ImpossibleValues) {
  EXPECT_EQ(ParseError("name: x\nego: {x: 0, y: 0}\ntime_limit: -5\n"),
            "s.yaml:3: time_limit: must be > 0, got -5");
  EXPECT_EQ(ParseError("name: x\nego: {x: 0, y: 0}\nphysics_rate: 100\n"),
            "s.yaml:3: physics_rate: must be >= 500 Hz, got 100");
  EXPECT_EQ(ParseError("name: x\nego: {x: 0, y: 0}\nseed: 1.5\n"),
            "s.yaml:3: seed: must be a whole number >= 0");
  EXPECT_NE(ParseError("name: x\nego: {x: 0, y: 0}\nnpcs:\n  - {name: a, lane: {start_s: 0, "
                       "offset: 0, speed: -3}}\n")
                .find("speeds must be finite and >= 0, got -3"),
            std::string::npos);
  EXPECT_NE(
      ParseError("name: x\nego: {x: 0, s: 3}\n").find("either as x, y (map frame) or as s, d"),
      std::string::npos);
  EXPECT_EQ(ParseError("name: x\n"),
            "s.yaml:1: ego: is required: {x, y} or {s, d}, optional yaw_deg and speed");
  EXPECT_NE(ParseError("name: [x\n").find("s.yaml:2: not valid YAML"), std::string::npos)
      << ParseError("name: [x\n");
}

TEST(ScenarioYaml, StartOffTheTrack) {
  const std::string error = LoadError("name: x\nego: {x: 0, y: 100}\n");
  EXPECT_NE(error.find("ego: start (0.00, 100.00) is off the track"), std::string::npos) << error;
}

TEST(ScenarioYaml, MalformedNpcCsvNamesItsFileAndLine) {
  const auto dir = TestDir();
  std::filesystem::create_directories(dir);
  WriteTextFile((dir / "bad.csv").string(),
                "x,y,z,rx,ry,rz,speed\n1,0,2,0,90,0,5\n4,0,6,0,90,zero,7\n");
  const std::string error =
      LoadError("name: x\nego: {x: -15, y: -6}\nnpcs:\n  - {name: a, csv: bad.csv}\n");
  EXPECT_NE(error.find("bad.csv:3: column 6 is not a number: 'zero'"), std::string::npos) << error;
}

TEST(ScenarioYaml, UnknownScenarioName) {
  try {
    LoadScenario("aichallenge2022");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "scenario 'aichallenge2022': not a built-in scenario (aichallenge2021-train, "
                 "blind-zone) and "
                 "no such file");
  }
}

TEST(ScenarioYaml, MissingReferencedFile) {
  const std::string error = LoadError("name: x\nvehicle: nocar.yaml\nego: {x: -15, y: -6}\n");
  EXPECT_NE(error.find("nocar.yaml: cannot read: No such file or directory"), std::string::npos)
      << error;
}

}  // namespace
}  // namespace slipstream
