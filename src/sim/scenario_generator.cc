#include "sim/scenario_generator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "sim/collision.h"
#include "sim/npc.h"

namespace slipstream {
namespace {

// Uniform double in [lo, hi) from the raw 64-bit output: std::uniform_real_distribution is not
// specified bit for bit across standard libraries, this is.
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Values written to the scenario file are rounded to mm and mm/s, so that the file, read back, is
// exactly the scenario that was generated.
double Milli(double v) { return std::round(v * 1000.0) / 1000.0; }

// One draw of grid slot i's NPC from `rng`.
NpcSpec DrawNpc(int i, double ego_s, double sign, const ScenarioDistribution& dist,
                std::mt19937_64& rng) {
  const double lines[3] = {dist.inner_offset, dist.center_offset, dist.outer_offset};
  struct Slot {
    double ahead;
    int line;
  };
  const Slot grid[5] = {{16.0, 0}, {16.0, 1}, {16.0, 2}, {1.2, 0}, {1.2, 1}};
  NpcSpec npc;
  npc.name = fmt::format("npc{}", i + 1);
  npc.source = NpcSource::kLane;
  LaneRouteSpec& route = npc.route;
  route.start_s = Milli(ego_s + grid[i].ahead);
  route.offset = sign * lines[grid[i].line];
  route.laps = dist.laps;
  const double speed = Milli(Uniform(rng, dist.min_speed, dist.max_speed));
  route.speed_profile = {{0.0, dist.start_speed}, {dist.ramp_length, speed}};
  if (Uniform(rng, 0.0, 1.0) < dist.speed_change_probability) {
    const double at = Milli(Uniform(rng, 500.0, 3000.0));
    route.speed_profile.push_back({at, speed});
    route.speed_profile.push_back(
        {at + dist.ramp_length, Milli(Uniform(rng, dist.min_speed, dist.max_speed))});
  }
  if (Uniform(rng, 0.0, 1.0) < dist.lane_change_probability) {
    const int line = grid[i].line;
    // A neighbouring line: the center goes either way, the others toward the center.
    const int target = line == 1 ? (Uniform(rng, 0.0, 1.0) < 0.5 ? 0 : 2) : 1;
    route.lane_changes.push_back(
        {Milli(Uniform(rng, 300.0, 3500.0)), sign * lines[target], dist.lane_change_length});
  }
  return npc;
}

}  // namespace

std::optional<NpcMeeting> FirstNpcMeeting(const Track& track, const ScenarioSpec& spec, double gap,
                                          double horizon) {
  struct Car {
    int index;
    NpcPath path;
    NpcState state;
    OrientedBox box;
  };
  std::vector<Car> cars;
  for (std::size_t i = 0; i < spec.npcs.size(); ++i) {
    const NpcSpec& npc = spec.npcs[i];
    if (npc.source != NpcSource::kLane) continue;
    Car car{static_cast<int>(i), MakeLaneRoute(track, npc.route, npc.name), {}, {}};
    car.state = NpcStateAt(car.path, 0.0);
    car.box.half_length = 0.5 * (npc.length + gap);
    car.box.half_width = 0.5 * (npc.width + gap);
    cars.push_back(std::move(car));
  }
  constexpr double kStep = 0.02;
  // Boxes whose centres are further apart than their half-diagonals together cannot touch.
  double reach = 0.0;
  for (const Car& car : cars)
    reach = std::max(reach, std::hypot(car.box.half_length, car.box.half_width));
  const double reach2 = 4.0 * reach * reach;
  for (int step = 0; step * kStep <= horizon; ++step) {
    bool moving = false;
    for (Car& car : cars) {
      if (step > 0) car.state = AdvanceNpc(car.state, car.path, kStep);
      car.box.center = car.state.pose.position;
      car.box.yaw = car.state.pose.yaw;
      moving = moving || !car.state.finished;
    }
    for (std::size_t a = 0; a < cars.size(); ++a) {
      for (std::size_t b = a + 1; b < cars.size(); ++b) {
        if (SquaredNorm(cars[a].box.center - cars[b].box.center) > reach2) continue;
        if (FindBoxContact(cars[a].box, cars[b].box)) {
          return NpcMeeting{step * kStep, cars[a].index, cars[b].index};
        }
      }
    }
    if (!moving) break;
  }
  return std::nullopt;
}

ScenarioSpec GenerateScenario(const Track& track, std::uint64_t seed,
                              const ScenarioDistribution& dist) {
  std::mt19937_64 rng(seed);
  ScenarioSpec spec;
  spec.name = fmt::format("generated-{}", seed);
  spec.seed = seed;
  // The training scenario's ego start (scenario.train.py: Unity (-15, 0, -6)).
  spec.ego.x = -15.0;
  spec.ego.y = -6.0;
  const double ego_s = track.ToFrenet({-15.0, -6.0}).s;
  const double sign = track.InsideSign();
  // Slot by slot, front row first: each NPC is drawn until it keeps clear of those before it, up
  // to kSlotDraws times; a field that leaves no room for the next slot (a car changing into the
  // line of a car beside it) is drawn again from the first slot. Redrawing the whole field at
  // every meeting would take ~100 draws: of seeds 1-200, 2 first draws had five NPCs that never
  // touched.
  constexpr int kSlotDraws = 50;
  for (int field = 0; field < dist.max_draws; ++field) {
    spec.npcs.clear();
    for (int i = 0; i < 5; ++i) {
      for (int draw = 0; draw < kSlotDraws; ++draw) {
        spec.npcs.push_back(DrawNpc(i, ego_s, sign, dist, rng));
        if (!FirstNpcMeeting(track, spec, dist.min_npc_gap, spec.time_limit)) break;
        spec.npcs.pop_back();
      }
      if (spec.npcs.size() != static_cast<std::size_t>(i + 1)) break;
    }
    if (spec.npcs.size() == 5) return spec;
  }
  throw std::runtime_error(
      fmt::format("scenario generator: seed {}: no field in {} draws kept its NPCs {} m apart",
                  seed, dist.max_draws, dist.min_npc_gap));
}

}  // namespace slipstream
