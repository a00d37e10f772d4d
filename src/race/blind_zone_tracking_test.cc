// Issue 19's blind zone, raced: in the blind-zone scenario (data/scenarios/blind-zone) car B runs
// in the center lane 65 m ahead of car A, which the ego follows in the outer lane; from the ego's
// LiDAR, A's tail covers B. With lanes.method tracks the tracker must keep B (coasting on its
// prediction) through the scans that see nothing of it, instead of deleting it.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "io/scenario_yaml.h"
#include "race/config_loader.h"
#include "race/race_runner.h"
#include "race/vehicle_limits.h"
#include "sim/lidar.h"

namespace slipstream {
namespace {

// Per scan, what the perception made of car B: was it detected, was a confirmed track on it.
struct ScanOfB {
  double stamp = 0.0;
  double range = 0.0;  // m, from the ego to B
  bool detected = false, tracked = false, coasting = false;
};

class WatchB : public AgentObserver {
 public:
  explicit WatchB(const std::map<double, Vec2>& truth_b) : truth_b_(&truth_b) {}
  void OnPerception(const msgs::PointCloud& cloud, const Pose2& ego,
                    const PerceptionPipeline& pipeline) override {
    // B's true centre at the scan's stamp (the physics steps' last pose at or before it).
    auto it = truth_b_->upper_bound(cloud.stamp + 1e-9);
    if (it == truth_b_->begin()) return;
    const Vec2 b = std::prev(it)->second;
    ScanOfB scan;
    scan.stamp = cloud.stamp;
    scan.range = Norm(b - Vec2{ego.x, ego.y});
    constexpr double kMatch = 2.5;  // m, centre to centre (the tracker's CLEAR MOT gate is 2)
    for (const Detection& d : pipeline.detections())
      scan.detected = scan.detected || Norm(d.box.center - b) <= kMatch;
    for (const TrackedObject& t : pipeline.tracked()) {
      if (t.confirmed && Norm(t.box.center - b) <= kMatch) {
        scan.tracked = true;
        scan.coasting = scan.coasting || t.coasting;
      }
    }
    scans.push_back(scan);
  }
  std::vector<ScanOfB> scans;

 private:
  const std::map<double, Vec2>* truth_b_;
};

// Per sensor: whether B is ever unseen within reach after its first track (with vlp32 it is, for
// five scans as the ego comes alongside it; with the competition sensor B is first seen at 43 m,
// hidden behind A and out of range before, and then seen on every scan within reach).
struct BlindZoneCase {
  const char* lidar;
  int min_unseen;
};

class BlindZoneTracking : public ::testing::TestWithParam<BlindZoneCase> {};

TEST_P(BlindZoneTracking, TheHiddenCarIsTrackedFromItsFirstSightAndCoastedWhenUnseen) {
  LoadedScenario loaded = LoadScenario("blind-zone");
  loaded.scenario.time_limit = 25.0;  // the approach, B overtaken, B falling behind
  RaceConfigBuilder builder;
  builder.ApplyFile("builtin:paper");
  builder.ApplyAssignment("perception.lanes.method=tracks", "test");
  const RaceConfig config = builder.Finish();
  const VehicleParams& vehicle = loaded.scenario.vehicle;
  const RaceLines lines = BuildRaceLines(loaded.track, SpeedProfileParamsOf(vehicle), vehicle.width,
                                         config.planning.lines);
  LidarSimulator lidar(loaded.track, LidarPreset(GetParam().lidar));
  std::map<double, Vec2> truth_b;
  WatchB watch(truth_b);
  StackRunHooks hooks;
  hooks.observer = &watch;
  hooks.on_step = [&](const World& world) { truth_b[world.Time()] = world.NpcPoseOf(1).position; };
  RunStack(loaded.track, loaded.scenario, lines, StackParamsOf(config, vehicle), lidar, hooks);

  // From B's first confirmed track on, while B is within reach (25 m: beyond it, behind the ego,
  // the sensor stops seeing it and the track is rightly deleted), every scan has a confirmed track
  // on B, coasting on its prediction in each scan that detected nothing of B.
  std::size_t first = 0;
  while (first < watch.scans.size() && !watch.scans[first].tracked) ++first;
  ASSERT_LT(first, watch.scans.size()) << "B was never tracked";
  int unseen = 0, coasted = 0, lost = 0;
  for (std::size_t k = first; k < watch.scans.size(); ++k) {
    const ScanOfB& s = watch.scans[k];
    if (s.range > 25.0) continue;
    if (!s.detected) ++unseen;
    if (!s.detected && s.tracked && s.coasting) ++coasted;
    if (!s.tracked) {
      ++lost;
      ADD_FAILURE() << "no track on B at t = " << s.stamp << " s, " << s.range << " m away"
                    << (s.detected ? " (detected)" : " (not detected)");
    }
  }
  EXPECT_EQ(lost, 0);
  EXPECT_EQ(coasted, unseen);
  EXPECT_GE(unseen, GetParam().min_unseen);
}

INSTANTIATE_TEST_SUITE_P(Sensors, BlindZoneTracking,
                         ::testing::Values(BlindZoneCase{"competition", 0},
                                           BlindZoneCase{"vlp32", 3}),
                         [](const auto& test) { return std::string(test.param.lidar); });

}  // namespace
}  // namespace slipstream
