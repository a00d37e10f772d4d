#include "eval/perception_eval.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "geometry/angles.h"
#include "perception/assignment.h"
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
double TrackingScore::RacingSpeedRmse() const {
  return racing_speed_matches > 0
             ? std::sqrt(racing_squared_speed_error / static_cast<double>(racing_speed_matches))
             : 0.0;
}

double TrackingScore::SpeedRmse() const {
  return mot.matches > 0 ? std::sqrt(squared_speed_error / static_cast<double>(mot.matches)) : 0.0;
}
double PredictionScore::Ade3() const {
  return predictions > 0 ? ade3_sum / static_cast<double>(predictions) : 0.0;
}
double PredictionScore::Fde1() const {
  return predictions > 0 ? fde1_sum / static_cast<double>(predictions) : 0.0;
}
double PredictionScore::Fde3() const {
  return predictions > 0 ? fde3_sum / static_cast<double>(predictions) : 0.0;
}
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
  PerceptionParams tracks_params = options.params;
  tracks_params.lanes.method = LaneMethod::kTracks;
  PerceptionPipeline paper(track, layout, paper_params);
  PerceptionPipeline frenet(track, layout, frenet_params);
  PerceptionPipeline tracks(track, layout, tracks_params);
  MotAccumulator mot_present(options.mot_gate), mot_seen(options.mot_gate);
  // For the prediction errors: the NPCs at every scan, and the predictions to check.
  struct TruthAt {
    double stamp;
    std::vector<Vec2> center;
    std::vector<double> d;
  };
  std::vector<TruthAt> history;
  struct Prediction {
    std::size_t scan, npc;
    std::vector<Vec2> path;  // at stamp + 0.1 k, k = 1..
  };
  std::vector<Prediction> predictions;
  const int range_bins =
      static_cast<int>(std::ceil(options.params.tracker.max_range / options.range_bin));
  std::vector<long long> in_range(static_cast<std::size_t>(range_bins), 0),
      tracked_in_range(static_cast<std::size_t>(range_bins), 0),
      seen_in_range(static_cast<std::size_t>(range_bins), 0),
      seen_tracked_in_range(static_cast<std::size_t>(range_bins), 0);
  // The two ground methods, for their labels only.
  PerceptionParams ray_params = paper_params, map_params = paper_params;
  ray_params.ground_method = GroundMethod::kRay;
  map_params.ground_method = GroundMethod::kMap;
  PerceptionPipeline ray_probe(track, layout, ray_params);
  PerceptionPipeline map_probe(track, layout, map_params);
  const RoadSurfaceGrid road(track, options.params.map_ground.cell,
                             options.params.map_ground.margin);
  ObjectDetector detector(track, road, options.params.detector);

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
    // Truth: the LiDAR points on each NPC this scan.
    std::vector<int> points_on(world.NumNpcs(), 0);
    for (const PointTruth& t : scan.truth) {
      if (t.kind == PointTruth::Kind::kCar && t.car_id >= 1 &&
          static_cast<std::size_t>(t.car_id) <= points_on.size())
        ++points_on[static_cast<std::size_t>(t.car_id - 1)];
    }
    const int min_points = options.params.detector.cluster.min_points;
    std::array<bool, 3> truth{};
    for (std::size_t n = 0; n < world.NumNpcs(); ++n) {
      if (points_on[n] == 0) continue;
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
      const PerceptionResult r = pipeline.Process(scan.cloud, ego, lane, world.EgoSpeed());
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
      const std::vector<Detection>& found =
          detector.Detect(paper.points_base(), paper.is_ground(), BaseOnRoad(track, ego, ego_f),
                          ego_f.s, {}, paper.face_flags());
      std::vector<std::size_t> seen;
      for (std::size_t n = 0; n < world.NumNpcs(); ++n) {
        if (points_on[n] >= min_points) seen.push_back(n);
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
    score(tracks, result.tracks);
    {
      // Tracking: the NPCs and the tracks in the crop region (the lanes' window along s).
      const auto in_region = [&](const Vec2& p) {
        const double c = std::cos(ego.yaw), sn = std::sin(ego.yaw);
        const Vec2 rel = p - base;
        if (!box.Contains({c * rel.x + sn * rel.y, -sn * rel.x + c * rel.y, 0.5})) return false;
        const double ds = PeriodicDifference(track.ToFrenet(p, ego_f.s).s, ego_f.s, track.Length());
        return ds >= -behind && ds <= ahead;
      };
      TruthAt truth_now{scan.cloud.stamp, {}, {}};
      std::vector<MotObject> present, seen, unseen_present;
      std::vector<std::size_t> present_npc;
      for (std::size_t n = 0; n < world.NumNpcs(); ++n) {
        const Vec2 center = world.NpcBox(n).center;
        truth_now.center.push_back(center);
        truth_now.d.push_back(track.ToFrenet(center, world.NpcTrackS(n)).d);
        if (!in_region(center)) continue;
        const MotObject o{static_cast<std::int64_t>(n), center};
        present.push_back(o);
        present_npc.push_back(n);
        (points_on[n] >= min_points ? seen : unseen_present).push_back(o);
      }
      std::vector<MotObject> hypotheses, hypotheses_seen;
      std::vector<const TrackedObject*> hypothesis_track, hypothesis_seen_track;
      for (const TrackedObject& t : tracks.tracked()) {
        if (!in_region(t.box.center)) continue;
        const MotObject h{static_cast<std::int64_t>(t.id), t.box.center};
        hypotheses.push_back(h);
        hypothesis_track.push_back(&t);
        bool on_hidden = false;
        for (const MotObject& u : unseen_present)
          on_hidden = on_hidden || Norm(u.position - h.position) <= options.mot_gate;
        if (!on_hidden) {
          hypotheses_seen.push_back(h);
          hypothesis_seen_track.push_back(&t);
        }
      }
      const auto add_speed_error = [&](TrackingScore& into, const TrackedObject& t,
                                       std::int64_t npc) {
        const double dv = t.Speed(track) - world.NpcStateAt(static_cast<std::size_t>(npc)).speed;
        into.squared_speed_error += dv * dv;
        if (scan.cloud.stamp >= options.racing_after) {
          into.racing_squared_speed_error += dv * dv;
          ++into.racing_speed_matches;
        }
      };
      const auto matched_pairs = mot_present.Update(present, hypotheses);
      for (const auto& [g, h] : matched_pairs) {
        const TrackedObject& t = *hypothesis_track[h];
        add_speed_error(result.tracking_present, t, present[g].id);
        const PredictedObject p =
            PredictObject(t, track, options.params.tracker, options.params.prediction);
        Prediction pred{history.size(), present_npc[g], {}};
        for (const PredictedState& x : p.path) pred.path.push_back(x.position);
        predictions.push_back(std::move(pred));
      }
      for (const auto& [g, h] : mot_seen.Update(seen, hypotheses_seen))
        add_speed_error(result.tracking_seen, *hypothesis_seen_track[h], seen[g].id);
      history.push_back(std::move(truth_now));
      // range90: every NPC within range, every track.
      const SensorToBase& m = options.params.sensor;
      const Vec2 sensor{base.x + std::cos(ego.yaw) * m.x - std::sin(ego.yaw) * m.y,
                        base.y + std::sin(ego.yaw) * m.x + std::cos(ego.yaw) * m.y};
      std::vector<std::size_t> near;
      for (std::size_t n = 0; n < world.NumNpcs(); ++n) {
        if (Norm(world.NpcBox(n).center - sensor) < options.params.tracker.max_range)
          near.push_back(n);
      }
      const std::vector<TrackedObject>& all = tracks.tracked();
      std::vector<double> cost(near.size() * all.size(), INFINITY);
      for (std::size_t r = 0; r < near.size(); ++r) {
        for (std::size_t c = 0; c < all.size(); ++c) {
          const double dist = Norm(world.NpcBox(near[r]).center - all[c].box.center);
          if (dist <= options.mot_gate) cost[r * all.size() + c] = dist;
        }
      }
      const Assignment a =
          SolveAssignment(cost, static_cast<int>(near.size()), static_cast<int>(all.size()));
      for (std::size_t r = 0; r < near.size(); ++r) {
        const auto bin = static_cast<std::size_t>(std::min(
            range_bins - 1,
            static_cast<int>(Norm(world.NpcBox(near[r]).center - sensor) / options.range_bin)));
        const int tracked = a.row_to_column[r] >= 0 ? 1 : 0;
        ++in_range[bin];
        tracked_in_range[bin] += tracked;
        if (points_on[near[r]] >= min_points) {
          ++seen_in_range[bin];
          seen_tracked_in_range[bin] += tracked;
        }
      }
    }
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
  result.tracking_present.mot = mot_present.summary();
  result.tracking_seen.mot = mot_seen.summary();
  // Predictions of NPCs that kept their lane (within 0.5 m of their offset) for the next 3 s.
  constexpr std::size_t kSteps3 = 30, kSteps1 = 10;
  for (const Prediction& p : predictions) {
    if (p.path.size() < kSteps3 || p.scan + kSteps3 >= history.size()) continue;
    const TruthAt& now = history[p.scan];
    bool kept = true, uniform = true;
    for (std::size_t k = 1; k <= kSteps3; ++k) {
      const TruthAt& later = history[p.scan + k];
      kept = kept && std::abs(later.d[p.npc] - now.d[p.npc]) <= 0.5;
      uniform = uniform && std::abs(later.stamp - now.stamp - 0.1 * static_cast<double>(k)) < 1e-6;
    }
    if (!kept || !uniform) continue;
    double sum = 0.0;
    for (std::size_t k = 1; k <= kSteps3; ++k)
      sum += Norm(p.path[k - 1] - history[p.scan + k].center[p.npc]);
    const double fde1 = Norm(p.path[kSteps1 - 1] - history[p.scan + kSteps1].center[p.npc]);
    const double fde3 = Norm(p.path[kSteps3 - 1] - history[p.scan + kSteps3].center[p.npc]);
    for (PredictionScore* t :
         {&result.tracking_present.prediction, now.stamp >= options.racing_after
                                                   ? &result.tracking_present.racing_prediction
                                                   : nullptr}) {
      if (t == nullptr) continue;
      t->ade3_sum += sum / static_cast<double>(kSteps3);
      t->fde1_sum += fde1;
      t->fde3_sum += fde3;
      ++t->predictions;
    }
  }
  result.tracking_seen.prediction = result.tracking_present.prediction;
  result.tracking_seen.racing_prediction = result.tracking_present.racing_prediction;
  // Bins without NPCs neither break the run nor extend it.
  const auto range90 = [&](const std::vector<long long>& npcs, const std::vector<long long>& hit) {
    double reach = 0.0;
    for (int b = 0; b < range_bins; ++b) {
      const auto ub = static_cast<std::size_t>(b);
      if (npcs[ub] == 0) continue;
      if (static_cast<double>(hit[ub]) < 0.9 * static_cast<double>(npcs[ub])) break;
      reach = (b + 1) * options.range_bin;
    }
    return reach;
  };
  result.range90 = range90(in_range, tracked_in_range);
  result.range90_seen = range90(seen_in_range, seen_tracked_in_range);
  result.range_npcs = in_range;
  result.range_tracked = tracked_in_range;
  result.range_seen = seen_in_range;
  result.range_seen_tracked = seen_tracked_in_range;
  result.mean_points = result.scans > 0 ? total_points / result.scans : 0.0;
  return result;
}

}  // namespace slipstream
