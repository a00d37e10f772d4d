// Perception per scan on consecutive scans recorded from the training race (the centerline test
// driver in the outer lane, from t = 20 s: 50 competition or 10 os128 scans): the pipeline
// (ray-ground filter + crop box + paper lane occupancy), against a straightforward reference of the
// same method measured in the same run; the same with the map's ground against it; and the
// euclidean clustering of the non-ground points against a k-d-tree flood fill.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "bench/bench_registry.h"
#include "geometry/angles.h"
#include "io/scenario_yaml.h"
#include "perception/euclidean_cluster.h"
#include "perception/kd_tree_cluster.h"
#include "perception/object_tracker.h"
#include "perception/pipeline.h"
#include "sim/centerline_driver.h"
#include "sim/lidar.h"
#include "sim/simulation.h"

namespace slipstream::bench {
namespace {

struct Recorded {
  msgs::PointCloud cloud;
  Pose2 ego;
  LaneId lane = LaneId::kOuter;
};

struct Recording {
  const LoadedScenario* loaded = nullptr;
  LaneLayout layout;
  std::vector<Recorded> scans;
};

const LoadedScenario& Training() {
  static const LoadedScenario loaded = LoadScenario("aichallenge2021-train");
  return loaded;
}

const Recording& Record(const std::string& preset) {
  static std::map<std::string, std::unique_ptr<Recording>> cache;
  auto& slot = cache[preset];
  if (slot) return *slot;
  slot = std::make_unique<Recording>();
  Recording& rec = *slot;
  rec.loaded = &Training();
  rec.layout = MakeLaneLayout(rec.loaded->track, WinningEntryLaneOffsets());
  Scenario scenario = rec.loaded->scenario;
  const int keep = preset == "os128" ? 10 : 50;
  scenario.time_limit = 20.0 + keep * 0.1 + 0.05;
  LidarSimulator lidar(rec.loaded->track, LidarPreset(preset));
  CenterlineDriverParams params;
  params.offset = -4.0;
  CenterlineDriver driver(rec.loaded->track, params, scenario.vehicle.Wheelbase());
  RunOptions options;
  options.lidar = &lidar;
  int count = 0;
  options.on_scan = [&](const LidarScan& scan, const World& world) {
    if (count++ < 200) return;  // the first 20 s
    const Vec2 base = world.EgoBaseLink();
    rec.scans.push_back({scan.cloud, {base.x, base.y, world.Ego().yaw}, LaneId::kOuter});
  };
  RunRace(rec.loaded->track, scenario, driver, options);
  return rec;
}

PerceptionParams Params() {
  PerceptionParams p;
  p.ground.sensor_height_m = p.sensor.z;
  return p;
}

void Pipeline(benchmark::State& state, const char* preset,
              GroundMethod ground = GroundMethod::kRay) {
  const Recording& rec = Record(preset);
  PerceptionParams params = Params();
  params.ground_method = ground;
  PerceptionPipeline pipeline(rec.loaded->track, rec.layout, params);
  // One pass before the clock starts, as in PipelineTracks.
  for (const Recorded& r : rec.scans)
    benchmark::DoNotOptimize(pipeline.Process(r.cloud, r.ego, r.lane));
  std::size_t i = 0;
  for (auto _ : state) {
    const Recorded& r = rec.scans[i++ % rec.scans.size()];
    benchmark::DoNotOptimize(pipeline.Process(r.cloud, r.ego, r.lane));
  }
  state.counters["scans"] = static_cast<double>(rec.scans.size());
}

// The pipeline with lanes.method tracks: detections, tracking and the occupancy from tracks. The
// recording is replayed in loops, each shifted in time (the tracker ignores a scan older than the
// last), so the tracker sees its cars go and come back as new ones once a loop.
void PipelineTracks(benchmark::State& state, const char* preset, GroundMethod ground,
                    double faces_min_step = 0.0) {
  const Recording& rec = Record(preset);
  PerceptionParams params = Params();
  params.ground_method = ground;
  params.map_ground.faces.min_step = faces_min_step;
  params.lanes.method = LaneMethod::kTracks;
  PerceptionPipeline pipeline(rec.loaded->track, rec.layout, params);
  std::vector<Recorded> scans = rec.scans;
  const double loop = 0.1 * static_cast<double>(scans.size()) + 1.0;
  // One pass before the clock starts: a race's pipeline works on buffers that earlier scans have
  // sized and paged in, and a fresh one per repetition would time their first touch.
  for (Recorded& r : scans) {
    benchmark::DoNotOptimize(pipeline.Process(r.cloud, r.ego, r.lane, 40.0));
    r.cloud.stamp += loop;
  }
  std::size_t i = 0;
  int tracks = 0;
  for (auto _ : state) {
    if (i > 0 && i % scans.size() == 0) {
      for (Recorded& r : scans) r.cloud.stamp += loop;
    }
    const Recorded& r = scans[i++ % scans.size()];
    const PerceptionResult result = pipeline.Process(r.cloud, r.ego, r.lane, 40.0);
    tracks += result.tracks;
    benchmark::DoNotOptimize(result);
  }
  state.counters["tracks_per_scan"] =
      static_cast<double>(tracks) / static_cast<double>(std::max<std::size_t>(1, i));
}

// The tracker alone on five scripted cars at 36–44 m/s spread over 80 m ahead of a sensor driving
// at 40 m/s on IMS, one detection each per scan.
void Tracker(benchmark::State& state) {
  const Track& track = Training().track;
  ObjectTracker tracker(track, TrackerParams{});
  std::vector<Detection> found(5);
  double t = 0.0, stamp = 0.0;  // t restarts when the cars lap; the stamps go on
  for (auto _ : state) {
    t += 0.1;
    stamp += 0.1;
    const double ego_s = WrapPeriodic(40.0 * t, track.Length());
    for (std::size_t k = 0; k < found.size(); ++k) {
      Detection& d = found[k];
      d.s = WrapPeriodic(
          20.0 + 16.0 * static_cast<double>(k) + (36.0 + 2.0 * static_cast<double>(k)) * t,
          track.Length());
      d.d = -4.0 + 2.0 * static_cast<double>(k % 3);
      d.box.center = track.ToMap(d.s, d.d);
      d.box.heading = track.Heading(d.s);
      d.box.length = 4.9;
      d.box.width = 1.9;
    }
    if (found[0].s < ego_s) t = 0.0;  // the scripted cars lapped: start over
    benchmark::DoNotOptimize(tracker.Update(found, stamp, track.ToMap(ego_s, -4.0), 40.0));
    benchmark::DoNotOptimize(tracker.ConfirmedAt(stamp + 0.02));
  }
}

// The same method written the straightforward way, as the winning Python did it: atan2 bins into
// freshly allocated rays, std::sort per ray, and per cropped point the distance to every window
// sample of every lane.
std::array<int, 3> ReferenceProcess(const Recorded& r, const LaneLayout& layout,
                                    const PerceptionParams& p) {
  const SensorToBase& m = p.sensor;
  const RayGroundParams& g = p.ground;
  std::vector<Vec3> pts;
  for (const auto& q : r.cloud.points) pts.push_back({q.x, q.y, q.z});
  std::vector<std::vector<std::size_t>> rays(static_cast<std::size_t>(g.azimuth_bins));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double rr = std::hypot(pts[i].x, pts[i].y);
    if (rr < g.min_radius_m) continue;
    const double a = std::atan2(pts[i].y, pts[i].x) + M_PI;
    rays[std::min(rays.size() - 1,
                  static_cast<std::size_t>(a / (2 * M_PI) * static_cast<double>(rays.size())))]
        .push_back(i);
  }
  std::vector<bool> ground(pts.size(), false);
  const double tl = std::tan(g.max_local_slope_deg * M_PI / 180),
               tg = std::tan(g.max_global_slope_deg * M_PI / 180),
               tr = std::tan(g.nonground_retro_thresh_deg * M_PI / 180);
  for (auto& ray : rays) {
    std::sort(ray.begin(), ray.end(), [&](std::size_t a, std::size_t b) {
      return std::hypot(pts[a].x, pts[a].y) < std::hypot(pts[b].x, pts[b].y);
    });
    double last_r = 0, last_z = -g.sensor_height_m, last_ground_z = -g.sensor_height_m,
           last_ground_r = 0;
    bool last_ground = false;
    std::size_t last_ground_index = 0;
    bool have_ground = false;
    for (const std::size_t i : ray) {
      const double rr = std::hypot(pts[i].x, pts[i].y), z = pts[i].z, h = z + g.sensor_height_m;
      const double dr = rr - last_r, dz = z - last_z;
      const bool in_global = std::abs(h) <= rr * tg && h <= g.max_global_height_thresh_m;
      bool gr;
      if (std::abs(dz) <= std::max(g.min_height_thresh_m, dr * tl)) {
        gr = last_ground || in_global;
      } else if (dz > 0 && dz > dr * tr) {
        gr = false;
        if (last_ground && have_ground && rr - last_ground_r <= g.max_provisional_ground_distance_m)
          ground[last_ground_index] = false;
      } else {
        gr = in_global && dr > g.max_provisional_ground_distance_m;
      }
      if (gr && z - last_ground_z > g.max_last_local_ground_thresh_m) gr = false;
      if (gr && h > g.max_global_height_thresh_m) gr = false;
      ground[i] = gr;
      if (gr) last_ground_index = i, last_ground_r = rr, last_ground_z = z, have_ground = true;
      last_r = rr, last_z = z, last_ground = gr;
    }
  }
  const CropBox box = PaperCropBox(r.lane, 1.0);
  const double c = std::cos(r.ego.yaw), s = std::sin(r.ego.yaw);
  std::array<int, 3> counts{};
  for (std::size_t lane = 0; lane < 3; ++lane) {
    const auto& samples = layout.samples[lane];
    std::size_t nearest = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      if (std::hypot(samples[k].x - r.ego.x, samples[k].y - r.ego.y) <
          std::hypot(samples[nearest].x - r.ego.x, samples[nearest].y - r.ego.y))
        nearest = k;
    }
    std::vector<Vec2> window;
    for (int k = -5; k <= 60; ++k) {
      const Vec2 q = samples[(nearest + samples.size() +
                              static_cast<std::size_t>(k + static_cast<int>(samples.size()))) %
                             samples.size()];
      const double dx = q.x - r.ego.x, dy = q.y - r.ego.y;
      window.push_back({c * dx + s * dy, -s * dx + c * dy});
    }
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vec3 b{pts[i].x + m.x, pts[i].y + m.y, pts[i].z + m.z};
      if (ground[i] || !box.Contains(b)) continue;
      bool hit = false;
      for (const Vec2& w : window) hit = hit || std::hypot(w.x - b.x, w.y - b.y) <= 1.4;
      counts[lane] += hit;
    }
  }
  return counts;
}

void Reference(benchmark::State& state, const char* preset) {
  const Recording& rec = Record(preset);
  const PerceptionParams params = Params();
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        ReferenceProcess(rec.scans[i++ % rec.scans.size()], rec.layout, params));
}

// The non-ground points of each recorded scan, in the base frame.
const std::vector<std::vector<Vec3>>& NonGround(const char* preset) {
  static std::map<std::string, std::vector<std::vector<Vec3>>> cache;
  auto [it, fresh] = cache.try_emplace(preset);
  if (!fresh) return it->second;
  const Recording& rec = Record(preset);
  PerceptionPipeline pipeline(rec.loaded->track, rec.layout, Params());
  for (const Recorded& r : rec.scans) {
    pipeline.Process(r.cloud, r.ego, r.lane);
    std::vector<Vec3> nonground;
    for (std::size_t k = 0; k < pipeline.points_base().size(); ++k) {
      if (!pipeline.is_ground()[k]) nonground.push_back(pipeline.points_base()[k]);
    }
    it->second.push_back(std::move(nonground));
  }
  return it->second;
}

// Our voxel-grid clustering, or (kd_tree) the k-d-tree radius-search flood fill it is measured
// against, on the same clouds; the grid's results are checked equal to the reference's first.
void Clustering(benchmark::State& state, const char* preset, bool kd_tree) {
  const std::vector<std::vector<Vec3>>& clouds = NonGround(preset);
  const ClusterParams params;
  EuclideanClusterer clusterer(params);
  std::vector<std::int32_t> labels, reference;
  if (!kd_tree) {
    for (const auto& cloud : clouds) {
      const std::size_t found = clusterer.Segment(cloud, labels).size();
      if (KdTreeEuclideanClusters(cloud, params, reference).size() != found ||
          labels != reference) {
        state.SkipWithError("the grid's clusters differ from the k-d tree's");
        return;
      }
    }
  }
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    const auto& cloud = clouds[i++ % clouds.size()];
    points += cloud.size();
    if (kd_tree) {
      benchmark::DoNotOptimize(KdTreeEuclideanClusters(cloud, params, labels));
    } else {
      benchmark::DoNotOptimize(clusterer.Segment(cloud, labels));
    }
  }
  state.counters["points_per_scan"] =
      static_cast<double>(points) / static_cast<double>(std::max<std::size_t>(1, i));
}

}  // namespace

void RegisterPerceptionBenchmarks(std::vector<BenchmarkCase>& cases) {
  cases.push_back({"perception/reference/competition", "",
                   "straightforward reference, competition scans",
                   [](benchmark::State& s) { Reference(s, "competition"); }});
  cases.push_back({"perception/pipeline/competition", "perception/reference/competition",
                   "ground + crop + paper lane occupancy, competition scans (target <= 50 us)",
                   [](benchmark::State& s) { Pipeline(s, "competition"); }});
  cases.push_back({"perception/reference/os128", "", "straightforward reference, os128 scans",
                   [](benchmark::State& s) { Reference(s, "os128"); }});
  cases.push_back({"perception/pipeline/os128", "perception/reference/os128",
                   "ground + crop + paper lane occupancy, os128 scans (target <= 3 ms)",
                   [](benchmark::State& s) { Pipeline(s, "os128"); }});
  cases.push_back({"perception/pipeline-map-ground/competition", "perception/pipeline/competition",
                   "the pipeline with the map's ground (the ray filter still runs, for the points "
                   "off the map): its cost over the ray filter's alone",
                   [](benchmark::State& s) { Pipeline(s, "competition", GroundMethod::kMap); }});
  cases.push_back({"perception/pipeline-map-ground/os128", "perception/pipeline/os128",
                   "the pipeline with the map's ground, os128 scans",
                   [](benchmark::State& s) { Pipeline(s, "os128", GroundMethod::kMap); }});
  cases.push_back(
      {"perception/pipeline-tracks/competition", "perception/pipeline/competition",
       "the pipeline with lanes.method tracks (detector + tracker + occupancy from "
       "tracks, ray ground; target <= 150 us)",
       [](benchmark::State& s) { PipelineTracks(s, "competition", GroundMethod::kRay); }});
  cases.push_back({"perception/pipeline-tracks/os128", "perception/pipeline/os128",
                   "the pipeline with lanes.method tracks, os128 scans (target <= 4 ms)",
                   [](benchmark::State& s) { PipelineTracks(s, "os128", GroundMethod::kRay); }});
  for (const char* preset : {"competition", "os128"}) {
    const std::string name = preset;
    cases.push_back(
        {"perception/pipeline-tracks-map/" + name, "perception/pipeline-tracks/" + name,
         "the pipeline with lanes.method tracks on the map's ground (the predictive "
         "strategy's), map_ground.faces off",
         [preset](benchmark::State& s) { PipelineTracks(s, preset, GroundMethod::kMap, 0.0); }});
    cases.push_back(
        {"perception/pipeline-tracks-map-faces/" + name, "perception/pipeline-tracks-map/" + name,
         "the same with map_ground.faces.min_step 0.03: the cost of finding the faces",
         [preset](benchmark::State& s) { PipelineTracks(s, preset, GroundMethod::kMap, 0.03); }});
  }
  cases.push_back({"perception/tracker/5-cars", "",
                   "the tracker's update and prediction with five cars (target <= 20 us)",
                   [](benchmark::State& s) { Tracker(s); }});
  for (const char* preset : {"competition", "os128"}) {
    const std::string name = preset;
    cases.push_back({"perception/clustering-kd-tree/" + name, "",
                     "the k-d-tree radius-search flood fill (PCL's EuclideanClusterExtraction "
                     "over nanoflann) of the non-ground points",
                     [preset](benchmark::State& s) { Clustering(s, preset, true); }});
    cases.push_back({"perception/clustering/" + name, "perception/clustering-kd-tree/" + name,
                     "our voxel-grid euclidean clustering of the same points, results checked "
                     "identical (target >= 10x the k-d tree)",
                     [preset](benchmark::State& s) { Clustering(s, preset, false); }});
  }
}

}  // namespace slipstream::bench
