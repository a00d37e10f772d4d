#include "eval/perception_eval.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "geometry/angles.h"
#include "sim/centerline_driver.h"
#include "sim/lidar.h"
#include "sim/simulation.h"

namespace slipstream {

namespace {

// part / (part + rest), 0 when both are 0: precision (rest = false positives) and recall (rest =
// false negatives) of every score here.
double Share(long long part, long long rest) {
  const long long all = part + rest;
  return all > 0 ? static_cast<double>(part) / static_cast<double>(all) : 0.0;
}

}  // namespace

double Confusion::Precision() const { return Share(true_positive, false_positive); }
double Confusion::Recall() const { return Share(true_positive, false_negative); }
double Confusion::Accuracy() const {
  return Share(true_positive + true_negative, false_positive + false_negative);
}
double GroundConfusion::Precision() const { return Share(true_positive, false_positive); }
double GroundConfusion::Recall() const { return Share(true_positive, false_negative); }
double DetectionScore::Precision() const { return Share(true_positive, false_positive); }
double DetectionScore::Recall() const { return Share(true_positive, false_negative); }
double DetectionScore::PositionRmse() const {
  return true_positive > 0 ? std::sqrt(squared_position_error / static_cast<double>(true_positive))
                           : 0.0;
}
double DetectionScore::HeadingRmseDeg() const {
  return true_positive > 0
             ? RadToDeg(std::sqrt(squared_heading_error / static_cast<double>(true_positive)))
             : 0.0;
}

PerceptionEvalResult EvaluatePerception(const LoadedScenario& loaded,
                                        const PerceptionEvalOptions& options) {
  const Track& track = loaded.track;
  const LaneLayout layout = MakeLaneLayout(track, WinningEntryLaneOffsets());
  PerceptionParams paper_params = options.params;
  paper_params.lanes.method = LaneMethod::kPaper;
  PerceptionParams frenet_params = options.params;
  frenet_params.lanes.method = LaneMethod::kFrenet;
  PerceptionPipeline paper(track, layout, paper_params);
  PerceptionPipeline frenet(track, layout, frenet_params);
  // The two ground methods, for their labels only.
  PerceptionParams ray_params = paper_params, map_params = paper_params;
  ray_params.ground_method = GroundMethod::kRay;
  map_params.ground_method = GroundMethod::kMap;
  PerceptionPipeline ray_probe(track, layout, ray_params);
  PerceptionPipeline map_probe(track, layout, map_params);
  const RoadSurfaceGrid road(track, options.params.map_ground.cell,
                             options.params.map_ground.margin);
  ObjectDetector detector(track, road, options.detector);

  LidarSimulator lidar(track, LidarPreset(options.lidar));
  CenterlineDriverParams driver_params;
  driver_params.offset = options.ego_offset;
  driver_params.max_speed = options.ego_speed;
  CenterlineDriver driver(track, driver_params, loaded.scenario.vehicle.Wheelbase());

  PerceptionEvalResult result;
  result.scenario = loaded.scenario.name;
  result.lidar = options.lidar;
  double total_points = 0.0;
  const double behind = options.params.lanes.samples_behind * layout.spacing;
  const double ahead = options.params.lanes.samples_ahead * layout.spacing;

  RunOptions run;
  run.lidar = &lidar;
  run.on_scan = [&](const LidarScan& scan, const World& world) {
    const Vec2 base = world.EgoBaseLink();
    const Pose2 ego{base.x, base.y, world.Ego().yaw};
    const FrenetPoint ego_f = world.EgoFrenet();
    // The ego's own lane: the one whose line is nearest.
    const LaneId lane = NearestLane(layout, ego_f.d);
    const CropBox box = PaperCropBox(lane, track.InsideSign());
    // Truth.
    std::array<bool, 3> truth{};
    for (std::size_t n = 0; n < world.NumNpcs(); ++n) {
      bool seen = false;
      for (const PointTruth& t : scan.truth)
        seen = seen || (t.kind == PointTruth::Kind::kCar && t.car_id == static_cast<int>(n) + 1);
      if (!seen) continue;
      const NpcPose& pose = world.NpcPoseOf(n);
      const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
      const Vec2 rel = pose.position - base;
      const Vec3 in_base{c * rel.x + s * rel.y, -s * rel.x + c * rel.y, 0.5};
      if (!box.Contains(in_base)) continue;
      const FrenetPoint f = track.ToFrenet(pose.position, ego_f.s + in_base.x);
      const double ds = PeriodicDifference(f.s, ego_f.s, track.Length());
      if (ds < -behind || ds > ahead) continue;
      const double half_width = world.NpcBox(n).half_width;
      for (std::size_t l = 0; l < 3; ++l) {
        if (std::abs(f.d - layout.offsets[l]) <= options.lane_half_width + half_width)
          truth[l] = true;
      }
    }
    const auto score = [&](PerceptionPipeline& pipeline, Confusion& confusion) {
      const PerceptionResult r = pipeline.Process(scan.cloud, ego, lane);
      for (std::size_t l = 0; l < 3; ++l) {
        const bool said = r.occupancy.occupied[l];
        if (said && truth[l]) ++confusion.true_positive;
        if (said && !truth[l]) {
          ++confusion.false_positive;
          const auto& mask = pipeline.lane_mask();
          const auto& indices = pipeline.cropped_indices();
          for (std::size_t k = 0; k < mask.size(); ++k) {
            if ((mask[k] >> l) & 1)
              ++confusion
                    .false_positive_points[static_cast<std::size_t>(scan.truth[indices[k]].kind)];
          }
        }
        if (!said && truth[l]) ++confusion.false_negative;
        if (!said && !truth[l]) ++confusion.true_negative;
      }
    };
    score(paper, result.paper);
    // Detections from the paper pipeline's points and labels (the options' ground method).
    {
      const std::vector<Detection>& found = detector.Detect(paper.points_base(), paper.is_ground(),
                                                            BaseOnRoad(track, ego, ego_f), ego_f.s);
      std::vector<std::size_t> seen;
      for (std::size_t n = 0; n < world.NumNpcs(); ++n) {
        int on_it = 0;
        for (const PointTruth& t : scan.truth)
          on_it += t.kind == PointTruth::Kind::kCar && t.car_id == static_cast<int>(n) + 1;
        if (on_it >= options.detector.cluster.min_points) seen.push_back(n);
      }
      // Greedy: the closest pair first.
      struct Pair {
        double distance;
        std::size_t detection, npc;
      };
      std::vector<Pair> pairs;
      for (std::size_t k = 0; k < found.size(); ++k) {
        for (const std::size_t n : seen) {
          const double distance = Norm(found[k].box.center - world.NpcBox(n).center);
          if (distance <= options.match_distance) pairs.push_back({distance, k, n});
        }
      }
      std::sort(pairs.begin(), pairs.end(),
                [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
      std::vector<bool> used_detection(found.size(), false), used_npc(world.NumNpcs(), false);
      DetectionScore& d = result.detections;
      for (const Pair& p : pairs) {
        if (used_detection[p.detection] || used_npc[p.npc]) continue;
        used_detection[p.detection] = used_npc[p.npc] = true;
        ++d.true_positive;
        d.squared_position_error += p.distance * p.distance;
        const double dh = WrapAngle(found[p.detection].box.heading - world.NpcBox(p.npc).yaw);
        d.squared_heading_error += dh * dh;
      }
      d.false_positive +=
          static_cast<long long>(std::count(used_detection.begin(), used_detection.end(), false));
      for (const std::size_t n : seen) d.false_negative += used_npc[n] ? 0 : 1;
    }
    score(frenet, result.frenet);
    const auto ground = [&](PerceptionPipeline& pipeline, GroundConfusion& confusion) {
      pipeline.Process(scan.cloud, ego, lane);
      const std::vector<Vec3>& points = pipeline.points_base();
      const std::vector<std::uint8_t>& is_ground = pipeline.is_ground();
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (!box.Contains(points[i])) continue;
        const PointTruth::Kind kind = scan.truth[i].kind;
        const bool truly = kind == PointTruth::Kind::kRoad || kind == PointTruth::Kind::kGround;
        if (is_ground[i] && truly) ++confusion.true_positive;
        if (is_ground[i] && !truly) ++confusion.false_positive;
        if (is_ground[i] && kind == PointTruth::Kind::kCar) ++confusion.car_as_ground;
        if (!is_ground[i] && truly) ++confusion.false_negative;
        if (!is_ground[i] && !truly) ++confusion.true_negative;
      }
    };
    ground(ray_probe, result.ground_ray);
    ground(map_probe, result.ground_map);
    total_points += static_cast<double>(scan.cloud.points.size());
    ++result.scans;
  };
  RunRace(track, loaded.scenario, driver, run);
  result.mean_points = result.scans > 0 ? total_points / result.scans : 0.0;
  return result;
}

}  // namespace slipstream
