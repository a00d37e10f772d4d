// Lane occupancy from tracks (lanes.method tracks) with perception.track_occupancy.tentative: a
// tentative track seen in this scan occupies its lane, so a car counts from its first detection,
// not only once the tracker has confirmed it.
#include <gtest/gtest.h>

#include <cmath>

#include "io/scenario_yaml.h"
#include "perception/pipeline.h"
#include "race/race_config.h"
#include "sim/centerline_driver.h"
#include "sim/lidar.h"
#include "sim/simulation.h"

namespace slipstream {
namespace {

TEST(TrackOccupancy, ATentativeTrackSeenNowOccupiesItsLane) {
  LoadedScenario loaded = LoadScenario("aichallenge2021-train");
  loaded.scenario.time_limit = 30.0;  // the grid, the launch and the approach onto the pack
  const LaneLayout layout = MakeLaneLayout(loaded.track, WinningEntryLaneOffsets());
  PerceptionParams params = RaceConfig{}.perception;
  params.ground_method = GroundMethod::kMap;
  params.lanes.method = LaneMethod::kTracks;
  params.track_occupancy.tentative = true;
  PerceptionPipeline with(loaded.track, layout, params);
  params.track_occupancy.tentative = false;
  PerceptionPipeline confirmed_only(loaded.track, layout, params);
  const double reach = params.track_occupancy.lane_half_width + 0.5 * params.tracker.car_width;

  LidarSimulator lidar(loaded.track, LidarPreset("competition"));
  CenterlineDriverParams driver_params;
  driver_params.offset = -3.2;  // the outer lane, behind the pack
  CenterlineDriver driver(loaded.track, driver_params, loaded.scenario.vehicle.Wheelbase());
  RunOptions options;
  options.lidar = &lidar;
  int scans = 0, gained = 0;
  options.on_scan = [&](const LidarScan& scan, const World& world) {
    const Vec2 base = world.EgoBaseLink();
    const Pose2 ego{base.x, base.y, world.Ego().yaw};
    const PerceptionResult a = with.Process(scan.cloud, ego, LaneId::kOuter, world.EgoSpeed());
    const PerceptionResult b =
        confirmed_only.Process(scan.cloud, ego, LaneId::kOuter, world.EgoSpeed());
    ++scans;
    // The same detections and tracks: the rule changes what occupies a lane, nothing else.
    ASSERT_EQ(a.detections, b.detections) << "at t = " << scan.cloud.stamp;
    ASSERT_EQ(a.tracks, b.tracks) << "at t = " << scan.cloud.stamp;
    ASSERT_EQ(confirmed_only.occupants().size(), confirmed_only.tracked().size());
    for (std::size_t l = 0; l < 3; ++l) {
      // A confirmed car occupies its lane either way.
      if (b.occupancy.occupied[l]) {
        ASSERT_TRUE(a.occupancy.occupied[l]) << "at t = " << scan.cloud.stamp;
      }
      if (!a.occupancy.occupied[l] || b.occupancy.occupied[l]) continue;
      // Occupied only with the rule: by a tentative track matched in this scan, near the lane.
      ++gained;
      bool found = false;
      for (const TrackedObject& t : with.occupants()) {
        found = found || (!t.confirmed && (t.history & 1u) != 0 &&
                          std::abs(t.d.x - layout.offsets[l]) <= reach + 0.5);
      }
      EXPECT_TRUE(found) << "lane " << l << " at t = " << scan.cloud.stamp;
    }
  };
  RunRace(loaded.track, loaded.scenario, driver, options);
  EXPECT_GT(scans, 250);
  EXPECT_GT(gained, 5) << "no lane was occupied by a car the tracker had not yet confirmed";
}

}  // namespace
}  // namespace slipstream
