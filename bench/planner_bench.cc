// The predictive planner's cycle on the built-in IMS with its lines as `race --preset slipstream`
// builds them: the ego at 45 m/s round the lap, five predicted cars around it (scripted: on the
// NPCs' inner, center and outer lines at 30–46 m/s, spread over ±120 m, so that some are ahead,
// beside and behind), one Decide per iteration — candidates, rollouts against every car, the
// choice — and the trajectory handed to the controller after it. Baseline: the paper's planning
// cycle (lane selector, gap keeping) and trajectory on the same positions.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "bench/bench_registry.h"
#include "geometry/angles.h"
#include "io/scenario_yaml.h"
#include "planning/planner.h"
#include "planning/predictive_planner.h"
#include "race/race_config.h"
#include "race/vehicle_limits.h"

namespace slipstream::bench {
namespace {

struct Setting {
  LoadedScenario loaded;
  RaceLines lines;
  StackParams params;
};

const Setting& Ims() {
  static const std::unique_ptr<Setting> setting = [] {
    auto s = std::make_unique<Setting>(Setting{LoadScenario("aichallenge2021-train"), {}, {}});
    RaceConfig config;
    config.planning.strategy = Strategy::kPredictive;
    config.planning.lines.grip_scale = 0.9;
    const VehicleParams& vehicle = s->loaded.scenario.vehicle;
    s->params = StackParamsOf(config, vehicle);
    s->lines = BuildRaceLines(s->loaded.track, SpeedProfileParamsOf(vehicle), vehicle.width,
                              config.planning.lines);
    s->lines.profile = LineLimits(SpeedProfileParamsOf(vehicle), config.planning.lines);
    return s;
  }();
  return *setting;
}

// The ego and five cars at cycle k (10 Hz): the ego 4.5 m further each cycle on the optimized
// line's offset, the cars on their lines at their own speeds.
struct Traffic {
  msgs::Odometry ego;
  std::vector<PredictedObject> cars;
};

Traffic At(const Setting& s, long k) {
  const Track& track = s.loaded.track;
  const double L = track.Length();
  const double t = 0.1 * static_cast<double>(k);
  Traffic out;
  const double ego_s = WrapPeriodic(500.0 + 45.0 * t, L);
  const Vec2 p = track.ToMap(ego_s, 0.0);
  out.ego.stamp = t;
  out.ego.x = p.x;
  out.ego.y = p.y;
  out.ego.yaw = track.Heading(ego_s);
  out.ego.linear_x = 45.0;
  constexpr double kOffsets[5] = {4.5, 0.0, -5.0, 4.5, 0.0};
  constexpr double kSpeeds[5] = {30.0, 38.0, 46.0, 42.0, 35.0};
  constexpr double kStarts[5] = {60.0, 25.0, -40.0, 120.0, -110.0};  // m from the ego at t = 0
  for (int i = 0; i < 5; ++i) {
    // Each car laps at its own speed relative to the ego, wrapped to within ±120 m of it.
    const double ahead = std::remainder(kStarts[i] + (kSpeeds[i] - 45.0) * t, 240.0);
    PredictedObject o;
    o.id = static_cast<std::uint32_t>(i + 1);
    o.time = t;
    o.s = WrapPeriodic(ego_s + ahead, L);
    o.d = kOffsets[i];
    o.v_s = kSpeeds[i];
    o.sigma_s = 0.3;
    o.sigma_d = 0.15;
    o.box.length = 4.9;
    o.box.width = 1.9;
    for (int j = 1; j <= 57; ++j) {
      PredictedState x;
      x.time = t + 0.1 * j;
      x.s = WrapPeriodic(o.s + o.v_s * 0.1 * j, L);
      x.d = o.d;
      x.sigma_s = 0.3 + 0.2 * 0.1 * j;
      x.sigma_d = 0.15 + 0.05 * 0.1 * j;
      x.sigma = x.sigma_s;
      o.path.push_back(x);
    }
    out.cars.push_back(std::move(o));
  }
  return out;
}

void Predictive(benchmark::State& state) {
  const Setting& s = Ims();
  PredictivePlanner planner(s.loaded.track, s.lines, s.params.planner.predictive,
                            s.params.planner.publisher);
  std::vector<Traffic> cycles;
  for (long k = 0; k < 1000; ++k) cycles.push_back(At(s, k));
  std::vector<double> times;
  double candidates = 0.0, feasible = 0.0;
  long i = 0;
  for (auto _ : state) {
    const Traffic& c = cycles[static_cast<std::size_t>(i++ % 1000)];
    const auto t0 = std::chrono::steady_clock::now();
    const PredictiveDecision& d = planner.Decide(c.cars, c.ego);
    const msgs::Trajectory trajectory = planner.Trajectory(c.ego);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    benchmark::DoNotOptimize(trajectory.points.data());
    candidates += static_cast<double>(d.candidates.size());
    feasible += d.feasible;
  }
  const auto n = static_cast<double>(times.size());
  std::sort(times.begin(), times.end());
  state.counters["p99_us"] = 1e6 * times[static_cast<std::size_t>(0.99 * (n - 1))];
  state.counters["candidates"] = candidates / n;
  state.counters["feasible"] = feasible / n;
}

void Paper(benchmark::State& state) {
  const Setting& s = Ims();
  Planner planner(s.loaded.track, s.lines, s.params.planner);
  std::vector<Traffic> cycles;
  for (long k = 0; k < 1000; ++k) cycles.push_back(At(s, k));
  long i = 0;
  for (auto _ : state) {
    const Traffic& c = cycles[static_cast<std::size_t>(i++ % 1000)];
    PerceivedScan scan;
    scan.stamp = c.ego.stamp;
    scan.delivered = c.ego.stamp;
    scan.counts = {static_cast<int>(i % 3) * 10, 0, 0};
    scan.nearest_ahead = {30.0, INFINITY, INFINITY};
    scan.ego = {c.ego.x, c.ego.y, c.ego.yaw};
    benchmark::DoNotOptimize(planner.Plan(scan, c.ego));
    const msgs::Trajectory trajectory = planner.Trajectory(c.ego);
    benchmark::DoNotOptimize(trajectory.points.data());
  }
}

}  // namespace

void RegisterPlannerBenchmarks(std::vector<BenchmarkCase>& cases) {
  cases.push_back({"planner/paper", "",
                   "the paper's planning cycle (lane selector, gap keeping) + trajectory", Paper});
  cases.push_back({"planner/predictive/5-cars", "planner/paper",
                   "predictive cycle: candidates rolled out against 5 predicted cars, the choice, "
                   "the trajectory (p99_us: its 99th percentile)",
                   Predictive});
}

}  // namespace slipstream::bench
