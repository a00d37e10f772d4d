// Under lanes.method tracks the pipeline classifies the points' lanes only when lane_mask() is
// asked for (the logs, perception-eval): on the same scans that mask must be the one lanes.method
// frenet computes in every Process (both classify the cropped points by their Frenet offset).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "io/scenario_yaml.h"
#include "perception/pipeline.h"
#include "race/race_config.h"
#include "sim/centerline_driver.h"
#include "sim/lidar.h"
#include "sim/simulation.h"

namespace slipstream {
namespace {

TEST(LaneMask, ClassifiedOnFirstUseUnderTracksEqualsFrenetsEveryScan) {
  LoadedScenario loaded = LoadScenario("aichallenge2021-train");
  loaded.scenario.time_limit = 30.0;  // the launch and the approach onto the pack
  const LaneLayout layout = MakeLaneLayout(loaded.track, WinningEntryLaneOffsets());
  PerceptionParams params = RaceConfig{}.perception;
  params.lanes.method = LaneMethod::kFrenet;
  PerceptionPipeline frenet(loaded.track, layout, params);
  params.lanes.method = LaneMethod::kTracks;
  PerceptionPipeline tracks(loaded.track, layout, params);

  LidarSimulator lidar(loaded.track, LidarPreset("competition"));
  CenterlineDriverParams driver_params;
  driver_params.offset = -3.2;  // the outer lane, behind the pack
  CenterlineDriver driver(loaded.track, driver_params, loaded.scenario.vehicle.Wheelbase());
  RunOptions options;
  options.lidar = &lidar;
  int scans = 0, marked = 0;
  options.on_scan = [&](const LidarScan& scan, const World& world) {
    const Vec2 base = world.EgoBaseLink();
    const Pose2 ego{base.x, base.y, world.Ego().yaw};
    frenet.Process(scan.cloud, ego, LaneId::kOuter, world.EgoSpeed());
    tracks.Process(scan.cloud, ego, LaneId::kOuter, world.EgoSpeed());
    ASSERT_EQ(tracks.cropped_indices(), frenet.cropped_indices()) << "at t = " << scan.cloud.stamp;
    const std::vector<std::uint8_t>& mask = tracks.lane_mask();
    ASSERT_EQ(mask, frenet.lane_mask()) << "at t = " << scan.cloud.stamp;
    ASSERT_EQ(&tracks.lane_mask(), &mask);  // asked twice: the same classification
    ++scans;
    for (const std::uint8_t m : mask) marked += m != 0 ? 1 : 0;
  };
  RunRace(loaded.track, loaded.scenario, driver, options);
  EXPECT_GT(scans, 250);
  EXPECT_GT(marked, 1000) << "the scans put few points in any lane: the comparison says little";
}

}  // namespace
}  // namespace slipstream
