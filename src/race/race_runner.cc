#include "race/race_runner.h"

#include <chrono>
#include <deque>
#include <iterator>
#include <memory>
#include <mutex>
#include <optional>

#include "common/input_error.h"
#include "control/tracking_error.h"
#include "geometry/angles.h"
#include "io/config_yaml.h"
#include "io/ros2_decode.h"
#include "race/race_cache.h"
#include "race/vehicle_limits.h"
#include "sim/lidar.h"

namespace slipstream {
namespace {

// The simulator's side of the boundary: messages in, through the faults, one command out. The
// stack gets each message as it would be once through ROS 2 (io/ros2_decode.h OverTheWire:
// nanosecond stamps, the yaw through its quaternion, float32 commands), so that the same stack
// across ROS 2 (`stack --ros2` + `race --driver ros2`) races the same race bit for bit.
class StackDriver : public EgoDriver {
 public:
  StackDriver(Agent& agent, FaultInjector& faults) : agent_(&agent), faults_(&faults) {}
  msgs::ControlCommand Drive(const msgs::Odometry& sent) override {
    return ros2::OverTheWire(Step(ros2::OverTheWire(sent)));
  }
  void OnPointCloud(const msgs::PointCloud& sent) override {
    msgs::PointCloud cloud = sent;
    cloud.stamp = ros2::OverTheWire(sent.stamp);
    Receive(cloud);
  }

 private:
  msgs::ControlCommand Step(const msgs::Odometry& odometry) {
    // Late scans arrive before the odometry of their instant, as on time ones do.
    while (!late_.empty() && late_.front().first <= odometry.stamp) {
      agent_->OnPointCloud(late_.front().second);
      late_.pop_front();
    }
    const std::optional<msgs::Odometry> received = faults_->Odometry(odometry);
    return received ? agent_->OnOdometry(*received) : agent_->OnClock(odometry.stamp);
  }
  void Receive(const msgs::PointCloud& cloud) {
    if (faults_->LoseScan()) return;
    const double delay = faults_->ScanDelay();
    if (faults_->config().lidar_dropout <= 0.0 && delay <= 0.0) {
      agent_->OnPointCloud(cloud);
      return;
    }
    msgs::PointCloud received = cloud;
    faults_->DropPoints(received);
    if (delay <= 0.0) {
      agent_->OnPointCloud(received);
    } else {
      // In arrival order: a later scan with a shorter delay overtakes an earlier one.
      const double arrival = cloud.stamp + delay;
      auto at = late_.end();
      while (at != late_.begin() && std::prev(at)->first > arrival) --at;
      late_.insert(at, {arrival, std::move(received)});
    }
  }

  Agent* agent_;
  FaultInjector* faults_;
  std::deque<std::pair<double, msgs::PointCloud>> late_;  // (arrival, scan)
};

// The LiDAR of the races on the built-in IMS track, kept for the next race of this process (a
// sweep worker's): its world mesh and BVH cost ~0.05 s to build, the same every time. A race takes
// it while no other race of the process holds it (else it builds its own); the simulator is reused
// between runs already (a race and its free lap), each scan setting every car it draws.
class BuiltinTrackLidar {
 public:
  struct Lease {
    std::unique_ptr<LidarSimulator> lidar;
    std::string key;  // empty: not to be kept
  };
  static Lease Take(const LoadedScenario& loaded, const std::string& lidar_name) {
    const ScenarioSpec& spec = loaded.spec;
    const bool builtin = spec.track.empty() && spec.map == "builtin:ims" && !spec.map_origin &&
                         !spec.map_origin_offset;
    Lease lease;
    if (builtin) {
      lease.key = lidar_name;
      const std::lock_guard<std::mutex> lock(mutex_);
      if (kept_ && key_ == lease.key) lease.lidar = std::move(kept_);
    }
    if (!lease.lidar) {
      lease.lidar = std::make_unique<LidarSimulator>(loaded.track, LidarPreset(lidar_name));
    }
    return lease;
  }
  static void Return(Lease lease) {
    if (lease.key.empty()) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    kept_ = std::move(lease.lidar);
    key_ = lease.key;
  }

 private:
  static inline std::mutex mutex_;
  static inline std::unique_ptr<LidarSimulator> kept_;
  static inline std::string key_;
};

}  // namespace

StackRun RunStack(const Track& track, const Scenario& scenario, const RaceLines& lines,
                  const StackParams& params, LidarSimulator& lidar, const StackRunHooks& hooks,
                  const FaultConfig& fault_config) {
  Agent agent(track, lines, params);
  agent.set_observer(hooks.observer);
  FaultInjector faults(fault_config, scenario.seed);
  if (fault_config.controller_nan > 0.0) {
    agent.set_controller_tap(
        [&faults](msgs::ControlCommand& c) { faults.CorruptControllerOutput(c); });
  }
  StackDriver driver(agent, faults);
  // After each control step, the true car against the trajectory that step published, from the
  // first time the car reaches kTrackingFrom: the launch from a grid slot beside the line is not
  // tracking.
  constexpr double kTrackingFrom = 10.0;  // m/s
  std::vector<double> lateral_errors, heading_errors;
  std::size_t controls_seen = 0;
  bool launched = false;
  StackRunHooks measured = hooks;
  measured.on_step = [&](const World& world) {
    if (hooks.on_step) hooks.on_step(world);
    if (agent.controls().size() == controls_seen) return;
    controls_seen = agent.controls().size();
    launched = launched || world.EgoSpeed() >= kTrackingFrom;
    if (!launched) return;
    const msgs::Trajectory& trajectory = agent.last_trajectory();
    if (trajectory.points.size() < 2) return;
    const TrackingError e = TrackingErrorOf(trajectory, world.EgoBaseLink());
    lateral_errors.push_back(e.lateral);
    heading_errors.push_back(WrapAngle(world.Ego().yaw - e.planned_yaw));
  };
  StackRun run = RunDriver(track, scenario, driver, lidar, measured);
  run.lateral_error = SummarizeAbsolute(std::move(lateral_errors));
  run.heading_error = SummarizeAbsolute(std::move(heading_errors));
  std::vector<double> perception, control;
  EgoLane last = EgoLane::kOuter;
  for (const ScanRecord& s : agent.scans()) {
    perception.push_back(params.perception_latency >= 0.0 ? params.perception_latency
                                                          : s.compute_time);
    run.lane_switches += s.selected != last ? 1 : 0;
    run.blocked_scans += s.reason == LaneDecisionReason::kBlocked ? 1 : 0;
    last = s.selected;
  }
  double iterations = 0.0;
  for (const ControlRecord& c : agent.controls()) {
    control.push_back(c.compute_time);
    iterations += c.qp_iterations;
    run.qp_not_converged += c.qp_converged ? 0 : 1;
  }
  run.mean_qp_iterations =
      agent.controls().empty() ? 0.0 : iterations / static_cast<double>(agent.controls().size());
  run.perception = Summarize(perception);
  run.control = Summarize(control);
  run.injected = faults.counts();
  run.degraded = agent.degraded();
  return run;
}

StackRun RunDriver(const Track& track, const Scenario& scenario, EgoDriver& driver,
                   LidarSimulator& lidar, const StackRunHooks& hooks) {
  RunOptions options;
  options.lidar = &lidar;
  options.stop_requested = hooks.stop_requested;
  options.observer = hooks.on_step;
  StackRun run;
  const auto t0 = std::chrono::steady_clock::now();
  run.result = RunRace(track, scenario, driver, options);
  run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

RaceLines RaceLinesFor(const LoadedScenario& loaded, const RaceConfig& config) {
  const VehicleParams& vehicle = loaded.scenario.vehicle;
  RaceLines lines =
      BuildRaceLines(loaded.track, SpeedProfileParamsOf(vehicle, config.planning.lines.speed_model),
                     vehicle.width, config.planning.lines);
  lines.profile = LineLimits(SpeedProfileParamsOf(vehicle, config.planning.lines.speed_model),
                             config.planning.lines);
  lines.speed_scale = config.planning.lines.speed_scale;
  return lines;
}

RaceSummary RunRaceWithFreeLap(const LoadedScenario& loaded, const RaceConfig& config,
                               const RaceOptions& options) {
  if (options.driver != nullptr && AnyFault(config.faults)) {
    throw InputError("faults: not with another driver (they are injected at the stack's side)");
  }
  const VehicleParams& vehicle = loaded.scenario.vehicle;
  const StackParams params = StackParamsOf(config, vehicle);
  // The free lap is the stack without faults (but for no_npcs: then it is the run).
  RaceConfig unfaulted = config;
  unfaulted.faults = FaultConfig{};
  const RaceConfig& free_lap_config = options.no_npcs ? config : unfaulted;
  // The cache holds repeatable runs only: the free lap not with no_npcs (it is the run, with its
  // logs) nor with a measured latency; the lines always.
  std::optional<RaceCache> cache;
  RaceCacheKeys keys;
  if (!options.cache_dir.empty()) {
    cache.emplace(options.cache_dir);
    keys = CacheKeysOf(loaded, options.scenario, unfaulted);
  }
  std::optional<RaceLines> cached_lines = cache ? cache->ReadLines(keys.lines) : std::nullopt;
  RaceLines lines = cached_lines ? std::move(*cached_lines) : RaceLinesFor(loaded, config);
  if (cache && !cached_lines) cache->WriteLines(keys.lines, lines);
  // The cache keeps the paths; the limits they were made with are the car's and the config's.
  lines.profile = LineLimits(SpeedProfileParamsOf(vehicle, config.planning.lines.speed_model),
                             config.planning.lines);
  lines.speed_scale = config.planning.lines.speed_scale;

  Scenario alone = loaded.scenario;
  alone.npcs.clear();
  // The logs record the race (or the free lap with no_npcs); opening them first makes a bad path
  // fail before minutes of racing.
  const Scenario& logged = options.no_npcs ? alone : loaded.scenario;
  std::unique_ptr<RaceRecorder> recorder;
  if (options.logs.Any() || options.live != nullptr) {
    recorder =
        std::make_unique<RaceRecorder>(loaded.track, logged, lines, options.logs, options.live);
  }
  const auto hooks = [&](bool logged_run) {
    StackRunHooks h;
    h.stop_requested = options.stop_requested;
    if (logged_run && recorder) {
      h.observer = recorder.get();
      h.on_step = [r = recorder.get()](const World& w) { r->OnStep(w); };
    }
    return h;
  };
  BuiltinTrackLidar::Lease lease = BuiltinTrackLidar::Take(loaded, config.lidar);
  LidarSimulator& lidar = *lease.lidar;

  const bool cache_free_lap = cache && !options.no_npcs && !config.latency.measured;
  std::optional<FreeLapEntry> cached =
      cache_free_lap ? cache->ReadFreeLap(keys.free_lap) : std::nullopt;
  // Parallel races of one sweep start with the same free lap: the first to claim it runs it, the
  // others race first and then wait for it (the first two races of a sweep used to run it twice).
  std::optional<RaceCache::Claim> claim;
  if (cache_free_lap && !cached) {
    claim = cache->TryClaimFreeLap(keys.free_lap);
    if (claim)
      cached = cache->ReadFreeLap(keys.free_lap);  // written between the read and the claim
  }
  const bool race_first = cache_free_lap && !cached && !claim;
  StackRun free_lap;
  const auto run_free_lap = [&] {
    if (cached) {
      free_lap.result.score.time = cached->time;
      free_lap.result.score.has_finished = cached->finished;
      free_lap.result.sim_time = cached->sim_time;
      return;
    }
    free_lap = options.no_npcs && options.driver != nullptr
                   ? RunDriver(loaded.track, alone, *options.driver, lidar, hooks(true))
                   : RunStack(loaded.track, alone, lines, StackParamsOf(free_lap_config, vehicle),
                              lidar, hooks(options.no_npcs), free_lap_config.faults);
    if (cache_free_lap && !free_lap.result.interrupted) {
      cache->WriteFreeLap(keys.free_lap,
                          {free_lap.result.score.time, free_lap.result.score.has_finished,
                           free_lap.result.sim_time});
    }
  };
  const auto run_race = [&] {
    if (options.driver != nullptr) {
      return RunDriver(loaded.track, loaded.scenario, *options.driver, lidar, hooks(true));
    }
    return RunStack(loaded.track, loaded.scenario, lines, params, lidar, hooks(true),
                    config.faults);
  };
  StackRun race;
  if (race_first) {
    race = run_race();
    if (!race.result.interrupted) {
      claim.emplace(cache->WaitForFreeLap(keys.free_lap));
      cached = cache->ReadFreeLap(keys.free_lap);  // absent if its runner was stopped or died
      run_free_lap();
    }
  } else {
    run_free_lap();
    race = options.no_npcs || free_lap.result.interrupted ? free_lap : run_race();
  }
  claim.reset();
  BuiltinTrackLidar::Return(std::move(lease));

  RaceSummary s;
  s.score = race.result.score;
  for (const ContactEvent& e : race.result.contacts) {
    if (e.first != 0) continue;  // two NPCs; with the ego, second is NPC second - 1
    const std::string& car = loaded.scenario.npcs.at(static_cast<std::size_t>(e.second - 1)).name;
    s.contact_events.push_back({e.t, car, e.point.x, e.point.y});
  }
  s.free_lap_finished = free_lap.result.score.has_finished;
  s.free_lap_time = free_lap.result.score.time;
  if (cache_free_lap) s.free_lap_cached = cached.has_value();
  s.no_npcs = options.no_npcs;
  s.scenario = loaded.scenario.name;
  s.config = config.name;
  s.strategy = std::string(NameOf(kStrategyNames, config.planning.strategy));
  s.controller = std::string(NameOf(kControllerNames, config.control.controller));
  s.solver = config.control.controller == ControllerKind::kMpc
                 ? std::string(NameOf(kMpcSolverNames, config.control.mpc.solver))
                 : "none";
  s.lidar = config.lidar;
  s.mpc_model = std::string(NameOf(kMpcModelNames, config.control.mpc.vehicle_model));
  s.nudge = config.planning.planner.nudge.enabled ? "on" : "off";
  s.grip_scale = config.planning.lines.grip_scale;
  s.differences = DifferencesFromDefaults(config);
  s.perception_latency = race.perception;
  s.latency_measured = config.latency.measured;
  s.lane_switches = race.lane_switches;
  s.blocked_scans = race.blocked_scans;
  s.control_latency = race.control;
  s.mean_qp_iterations = race.mean_qp_iterations;
  s.qp_not_converged = race.qp_not_converged;
  s.lateral_error = race.lateral_error;
  s.heading_error = race.heading_error;
  s.faults_injected = race.injected;
  s.faults_handled = race.degraded;
  s.raceline_solve_time = cached_lines ? 0.0 : lines.raceline_solve_time;
  s.sim_time = race.result.sim_time;
  s.wall_time = race.wall + (options.no_npcs ? 0.0 : free_lap.wall);
  s.free_lap_sim_time = options.no_npcs || cached ? 0.0 : free_lap.result.sim_time;
  s.interrupted = race.result.interrupted;
  if (recorder) {
    const nlohmann::ordered_json meta = {
        {"scenario", s.scenario},
        {"strategy", s.strategy},
        {"controller", s.controller},
        {"lidar", s.lidar},
        {"latency", config.latency.measured ? std::string("measured")
                                            : FormatConfigValue(config.latency.perception) + " s"},
        {"npcs", !options.no_npcs}};
    recorder->Finish(race.result, meta, ToJson(s));
    for (const auto& [kind, path, bytes] : recorder->written()) s.files.emplace_back(kind, path);
  }
  return s;
}

}  // namespace slipstream
