// Raceline optimization per track: the minimum-curvature solve as `slipstream raceline --objective
// min-curvature` runs it (sequential QP, coarse-grid start), against the same solve started from
// the centerline (the straightforward way, same optimum) in the same run; the full lap-time
// search the default `raceline` command runs; and the minimum-time optimization from it. Tracks:
// the built-in IMS race map, the six TUM racetrack-database tracks in ../shared/data/tracks (or
// $SLIPSTREAM_TRACKS_DIR) and Suzuka, the database's circuit that crosses itself (tests/data/tum
// unless the tracks directory has it).
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

#include "bench/bench_registry.h"
#include "race/vehicle_limits.h"
#include "raceline/lap_time_search.h"
#include "raceline/min_curvature.h"
#include "raceline/min_time.h"
#include "track/builtin_tracks.h"
#include "track/tum_csv.h"

namespace slipstream::bench {
namespace {

constexpr const char* kSharedTracks[] = {"Budapest", "Catalunya",   "IMS",
                                         "Monza",    "Silverstone", "Spa"};

std::string TracksDir() {
  if (const char* dir = std::getenv("SLIPSTREAM_TRACKS_DIR")) return dir;
  return SLIPSTREAM_DEFAULT_TRACKS_DIR;
}

// Loads once per name; null when a shared track file is not there.
const Track* LoadTrack(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Track>> cache;
  auto& slot = cache[name];
  if (!slot) {
    if (name == "ims-race-map") {
      slot = std::make_unique<Track>(LoadBuiltinImsTrack());
    } else {
      std::string path = TracksDir() + "/tracks/" + name + ".csv";
      if (name == "Suzuka" && !std::filesystem::exists(path)) {
        path = std::string(SLIPSTREAM_SOURCE_DIR) + "/tests/data/tum/Suzuka.csv";
      }
      if (!std::filesystem::exists(path)) return nullptr;
      slot = std::make_unique<Track>(LoadTumTrack(path));
    }
  }
  return slot.get();
}

// The track, or null with the benchmark marked skipped (its file is not there).
const Track* TrackOrSkip(benchmark::State& state, const std::string& name) {
  const Track* track = LoadTrack(name);
  if (!track) {
    state.SkipWithError(("no track file for " + name + " under " + TracksDir()).c_str());
  }
  return track;
}

void Solve(benchmark::State& state, const std::string& name, int coarsening) {
  const Track* track = TrackOrSkip(state, name);
  if (!track) return;
  MinCurvatureOptions options;
  options.coarsening = coarsening;
  MinCurvatureResult result;
  for (auto _ : state) {
    result = OptimizeMinimumCurvature(*track, options);
    benchmark::DoNotOptimize(result.points.data());
  }
  if (result.status != MinCurvatureStatus::kConverged) {
    state.SkipWithError(result.message.c_str());
    return;
  }
  state.counters["points"] = static_cast<double>(result.points.size());
  state.counters["linearizations"] = result.iterations;
  state.counters["qp_iterations"] = result.qp_iterations;
}

void LapTimeSearch(benchmark::State& state, const std::string& name) {
  const Track* track = TrackOrSkip(state, name);
  if (!track) return;
  const SpeedProfileParams profile = SpeedProfileParamsOf(VehicleParams{});
  LapTimeSearchResult result;
  for (auto _ : state) {
    result = SearchLapTimeBlend(*track, MinCurvatureOptions{}, profile);
    // Not DoNotOptimize(result.evaluation.lap_time): Google Benchmark 1.7's "+m,r" constraint on
    // a double field wrote a pointer's bits over it here (the lap_time_s counter read 6.95e-310).
    benchmark::DoNotOptimize(result.lap_times.data());
  }
  state.counters["solves"] = static_cast<double>(result.weights.size());
  state.counters["lap_time_s"] = result.evaluation.lap_time;
}

// `raceline --objective min-time` less its start: the minimum-time optimization from the
// lap-time blend (computed once, outside the timing), then EvaluateLine as the command does.
void MinTime(benchmark::State& state, const std::string& name) {
  const Track* track = TrackOrSkip(state, name);
  if (!track) return;
  const SpeedProfileParams profile = SpeedProfileParamsOf(VehicleParams{});
  const LapTimeSearchResult blend = SearchLapTimeBlend(*track, MinCurvatureOptions{}, profile);
  if (!blend.ok) {
    state.SkipWithError(blend.message.c_str());
    return;
  }
  MinTimeResult result;
  LineEvaluation line;
  for (auto _ : state) {
    result = OptimizeMinimumTime(*track, MinCurvatureOptions{}, blend.line, profile);
    line = EvaluateLine(*track, result.points, profile);
    benchmark::DoNotOptimize(result.offset.data());
  }
  if (line.status != LineEvaluationStatus::kOk) {
    state.SkipWithError(line.message.c_str());
    return;
  }
  state.counters["km"] = track->Length() / 1000.0;
  state.counters["steps"] = result.iterations;
  state.counters["lap_time_s"] = line.lap_time;
  state.counters["blend_lap_time_s"] = blend.evaluation.lap_time;
}

}  // namespace

void RegisterRacelineBenchmarks(std::vector<BenchmarkCase>& cases) {
  std::vector<std::string> names = {"ims-race-map"};
  for (const char* t : kSharedTracks) names.emplace_back(t);
  names.emplace_back("Suzuka");
  for (const std::string& name : names) {
    cases.push_back({"raceline/min-curvature/" + name, "raceline/min-curvature-cold/" + name,
                     "minimum-curvature line of " + name + " (3 m step, coarse-grid start)",
                     [name](benchmark::State& s) { Solve(s, name, 4); }});
    cases.push_back({"raceline/min-curvature-cold/" + name, "",
                     "the same solve started from the centerline",
                     [name](benchmark::State& s) { Solve(s, name, 1); }});
  }
  for (const std::string name : {"ims-race-map", "Monza", "Suzuka"}) {
    cases.push_back(
        {"raceline/lap-time/" + name, "",
         "the default `raceline` objective on " + name + ": lap-time search over length weights",
         [name](benchmark::State& s) { LapTimeSearch(s, name); }});
    cases.push_back({"raceline/min-time/" + name, "raceline/lap-time/" + name,
                     "`raceline --objective min-time` on " + name +
                         " after the blend it starts from: the minimum-time optimization and the "
                         "evaluation of its line",
                     [name](benchmark::State& s) { MinTime(s, name); }});
  }
}

}  // namespace slipstream::bench
