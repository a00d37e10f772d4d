// The lanes under lanes.method tracks, on the training race's first 30 s (the grid, the launch
// and the approach onto the pack) with the centerline test driver in the outer lane, behind the
// pack, and the competition sensor:
// - the pipeline classifies the points' lanes only when lane_mask() is asked for (the logs,
//   perception-eval); on the same scans that mask must be the one lanes.method frenet computes in
//   every Process (both classify the cropped points by their Frenet offset);
// - with perception.track_occupancy.tentative a tentative track seen in this scan occupies its
//   lane, so a car counts from its first detection, not only once the tracker has confirmed it;
// - with map_ground.faces the returns standing in front of the road are cars' (or walls'), never
//   the road's, and the detector finds more cars with them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "io/scenario_yaml.h"
#include "perception/pipeline.h"
#include "race/race_config.h"
#include "sim/centerline_driver.h"
#include "sim/lidar.h"
#include "sim/simulation.h"

namespace slipstream {
namespace {

// Calls `on_scan` with each scan of that drive, the ego's pose and speed, and the points' truth.
void DriveBehindThePack(const LoadedScenario& loaded,
                        const std::function<void(const msgs::PointCloud&, const Pose2&, double,
                                                 const std::vector<PointTruth>&)>& on_scan) {
  Scenario scenario = loaded.scenario;
  scenario.time_limit = 30.0;
  LidarSimulator lidar(loaded.track, LidarPreset("competition"));
  CenterlineDriverParams driver_params;
  driver_params.offset = -3.2;  // the outer lane
  CenterlineDriver driver(loaded.track, driver_params, scenario.vehicle.Wheelbase());
  RunOptions options;
  options.lidar = &lidar;
  options.on_scan = [&](const LidarScan& scan, const World& world) {
    const Vec2 base = world.EgoBaseLink();
    on_scan(scan.cloud, Pose2{base.x, base.y, world.Ego().yaw}, world.EgoSpeed(), scan.truth);
  };
  RunRace(loaded.track, scenario, driver, options);
}

TEST(TrackLanes, MaskClassifiedOnFirstUseEqualsFrenetsEveryScan) {
  const LoadedScenario loaded = LoadScenario("aichallenge2021-train");
  const LaneLayout layout = MakeLaneLayout(loaded.track, WinningEntryLaneOffsets());
  PerceptionParams params = RaceConfig{}.perception;
  params.lanes.method = LaneMethod::kFrenet;
  PerceptionPipeline frenet(loaded.track, layout, params);
  params.lanes.method = LaneMethod::kTracks;
  PerceptionPipeline tracks(loaded.track, layout, params);

  int scans = 0, marked = 0;
  DriveBehindThePack(loaded, [&](const msgs::PointCloud& cloud, const Pose2& ego, double speed,
                                 const std::vector<PointTruth>&) {
    frenet.Process(cloud, ego, LaneId::kOuter, speed);
    tracks.Process(cloud, ego, LaneId::kOuter, speed);
    ASSERT_EQ(tracks.cropped_indices(), frenet.cropped_indices()) << "at t = " << cloud.stamp;
    const std::vector<std::uint8_t>& mask = tracks.lane_mask();
    ASSERT_EQ(mask, frenet.lane_mask()) << "at t = " << cloud.stamp;
    ASSERT_EQ(&tracks.lane_mask(), &mask);  // asked twice: the same classification
    ++scans;
    for (const std::uint8_t m : mask) marked += m != 0 ? 1 : 0;
  });
  EXPECT_GT(scans, 250);
  EXPECT_GT(marked, 1000) << "the scans put few points in any lane: the comparison says little";
}

TEST(TrackLanes, ATentativeTrackSeenNowOccupiesItsLane) {
  const LoadedScenario loaded = LoadScenario("aichallenge2021-train");
  const LaneLayout layout = MakeLaneLayout(loaded.track, WinningEntryLaneOffsets());
  PerceptionParams params = RaceConfig{}.perception;
  params.ground_method = GroundMethod::kMap;
  params.lanes.method = LaneMethod::kTracks;
  params.track_occupancy.tentative = true;
  PerceptionPipeline with(loaded.track, layout, params);
  params.track_occupancy.tentative = false;
  PerceptionPipeline confirmed_only(loaded.track, layout, params);
  const double reach = params.track_occupancy.lane_half_width + 0.5 * params.tracker.car_width;

  int scans = 0, gained = 0;
  DriveBehindThePack(loaded, [&](const msgs::PointCloud& cloud, const Pose2& ego, double speed,
                                 const std::vector<PointTruth>&) {
    const PerceptionResult a = with.Process(cloud, ego, LaneId::kOuter, speed);
    const PerceptionResult b = confirmed_only.Process(cloud, ego, LaneId::kOuter, speed);
    ++scans;
    // The same detections and tracks: the rule changes what occupies a lane, nothing else.
    ASSERT_EQ(a.detections, b.detections) << "at t = " << cloud.stamp;
    ASSERT_EQ(a.tracks, b.tracks) << "at t = " << cloud.stamp;
    ASSERT_EQ(confirmed_only.occupants().size(), confirmed_only.tracked().size());
    for (std::size_t l = 0; l < 3; ++l) {
      // A confirmed car occupies its lane either way.
      if (b.occupancy.occupied[l]) {
        ASSERT_TRUE(a.occupancy.occupied[l]) << "at t = " << cloud.stamp;
      }
      if (!a.occupancy.occupied[l] || b.occupancy.occupied[l]) continue;
      // Occupied only with the rule: by a tentative track matched in this scan, near the lane.
      ++gained;
      bool found = false;
      for (const TrackedObject& t : with.occupants()) {
        found = found || (!t.confirmed && t.SeenInLastScan() &&
                          std::abs(t.d.x - layout.offsets[l]) <= reach + 0.5);
      }
      EXPECT_TRUE(found) << "lane " << l << " at t = " << cloud.stamp;
    }
  });
  EXPECT_GT(scans, 250);
  EXPECT_GT(gained, 5) << "no lane was occupied by a car the tracker had not yet confirmed";
}

TEST(TrackLanes, FacesInFrontOfTheRoadAreNeverTheRoad) {
  const LoadedScenario loaded = LoadScenario("aichallenge2021-train");
  const LaneLayout layout = MakeLaneLayout(loaded.track, WinningEntryLaneOffsets());
  PerceptionParams params = RaceConfig{}.perception;
  params.ground_method = GroundMethod::kMap;
  params.lanes.method = LaneMethod::kTracks;
  params.map_ground.faces.min_step = 0.0;
  PerceptionPipeline without(loaded.track, layout, params);
  params.map_ground.faces.min_step = RoadFaceParams{}.min_step;
  ASSERT_GT(params.map_ground.faces.min_step, 0.0);
  PerceptionPipeline with(loaded.track, layout, params);

  int car_faces = 0, road_faces = 0, found_with = 0, found_without = 0;
  DriveBehindThePack(loaded, [&](const msgs::PointCloud& cloud, const Pose2& ego, double speed,
                                 const std::vector<PointTruth>& truth) {
    found_with += with.Process(cloud, ego, LaneId::kOuter, speed).detections;
    found_without += without.Process(cloud, ego, LaneId::kOuter, speed).detections;
    ASSERT_TRUE(without.face_flags().empty());
    const std::span<const std::uint8_t> faces = with.face_flags();
    ASSERT_EQ(faces.size(), truth.size()) << "at t = " << cloud.stamp;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      if (!faces[i]) continue;
      EXPECT_FALSE(with.is_ground()[i]) << "a face left as ground at t = " << cloud.stamp;
      const PointTruth::Kind kind = truth[i].kind;
      car_faces += kind == PointTruth::Kind::kCar ? 1 : 0;
      road_faces += kind == PointTruth::Kind::kRoad || kind == PointTruth::Kind::kGround ? 1 : 0;
    }
  });
  EXPECT_EQ(road_faces, 0);
  EXPECT_GT(car_faces, 100) << "the lowest lasers' returns on the cars were not found";
  EXPECT_GT(found_with, found_without) << "the faces found no car the height rule had lost";
}

}  // namespace
}  // namespace slipstream
