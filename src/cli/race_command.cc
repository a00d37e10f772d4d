// `slipstream race`: the paper's stack (LiDAR lane occupancy → lane selector → trajectory
// publisher → MPC) racing a scenario in the simulator, with the free lap of the same car and stack
// alone for comparison.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/score_json.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "io/scenario_yaml.h"
#include "io/vehicle_limits.h"
#include "sim/lidar.h"
#include "sim/simulation.h"
#include "stack/agent.h"

namespace slipstream::cli {
namespace {

// The simulator's side of the boundary: messages in, one command out.
class StackDriver : public EgoDriver {
 public:
  explicit StackDriver(Agent& agent) : agent_(&agent) {}
  msgs::ControlCommand Drive(const msgs::Odometry& odometry) override {
    return agent_->OnOdometry(odometry);
  }
  void OnPointCloud(const msgs::PointCloud& cloud) override { agent_->OnPointCloud(cloud); }

 private:
  Agent* agent_;
};

struct Latency {
  double mean = 0.0, p99 = 0.0, max = 0.0;
  int samples = 0;
};

Latency Summarize(std::vector<double> values) {
  Latency l;
  if (values.empty()) return l;
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (const double v : values) sum += v;
  l.samples = static_cast<int>(values.size());
  l.mean = sum / static_cast<double>(values.size());
  l.p99 = values[static_cast<std::size_t>(0.99 * static_cast<double>(values.size() - 1))];
  l.max = values.back();
  return l;
}

struct RaceRun {
  SimulationResult result;
  Latency perception, control;
  int switches = 0;
  int blocked_scans = 0;
  int qp_not_converged = 0;
  double mean_qp_iterations = 0.0;
  double wall = 0.0;
};

struct RaceState {
  std::string scenario = "aichallenge2021-train";
  std::string strategy = "paper";
  std::string controller = "mpc";
  std::string lidar = "competition";
  std::string latency = "0.02";
  std::string solver = "constrained";
  std::string weights = "paper";
  int pause_scans = 10;
  double optimized_gate = 25.0;
  double speed_scale = 1.0;
  double grip_scale = 0.8;
  bool no_npcs = false;
  bool json = false;
  std::string trace;
};

RaceRun RunOnce(const LoadedScenario& loaded, const Scenario& scenario, const StackLanes& lanes,
                const StackParams& params, const std::string& lidar_preset,
                const std::string& trace_path) {
  Agent agent(loaded.track, lanes, params);
  StackDriver driver(agent);
  LidarSimulator lidar(loaded.track, LidarPreset(lidar_preset));
  RunOptions options;
  options.lidar = &lidar;
  std::string trace = "t,x,y,yaw,vx,vy,yaw_rate,steering,s,d,lane,cmd_steering,cmd_accel\n";
  long long step = 0;
  const auto every = static_cast<long long>(scenario.physics_rate / 10.0);
  if (!trace_path.empty()) {
    options.observer = [&](const World& world) {
      if (step++ % every != 0) return;
      const VehicleState& e = world.Ego();
      const Vec2 base = world.EgoBaseLink();
      const FrenetPoint f = loaded.track.ToFrenet(base, world.EgoTrackS());
      trace += fmt::format(
          "{:.3f},{:.3f},{:.3f},{:.5f},{:.3f},{:.3f},{:.5f},{:.5f},{:.2f},{:.3f},{},{:.5f},{:.3f}"
          "\n",
          world.Time(), base.x, base.y, e.yaw, e.vx, e.vy, e.yaw_rate, e.steering, f.s, f.d,
          ToString(agent.selected_lane()), agent.last_command().steering_angle,
          agent.last_command().acceleration);
    };
  }
  RaceRun run;
  const auto t0 = std::chrono::steady_clock::now();
  run.result = RunRace(loaded.track, scenario, driver, options);
  run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!trace_path.empty()) WriteTextFile(trace_path, trace);
  std::vector<double> perception, control;
  EgoLane last = EgoLane::kOuter;
  for (const ScanRecord& s : agent.scans()) {
    perception.push_back(params.perception_latency >= 0.0 ? params.perception_latency
                                                          : s.compute_time);
    run.switches += s.selected != last ? 1 : 0;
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
  return run;
}

nlohmann::ordered_json LatencyJson(const Latency& l) {
  return {{"mean", l.mean}, {"p99", l.p99}, {"max", l.max}, {"samples", l.samples}};
}

int Run(const RaceState& state) {
  const LoadedScenario loaded = LoadScenario(state.scenario);
  StackParams params;
  params.controller =
      state.controller == "mpc" ? ControllerKind::kMpc : ControllerKind::kPurePursuit;
  params.mpc.solver =
      state.solver == "constrained" ? MpcSolver::kConstrained : MpcSolver::kUnconstrained;
  params.mpc.weights = state.weights == "paper" ? PaperWeights() : BaselineWeights();
  const VehicleParams& vehicle = loaded.scenario.vehicle;
  params.mpc.model.wheelbase = vehicle.Wheelbase();
  params.mpc.max_steering = vehicle.max_steering_angle;
  params.mpc.max_steering_rate = vehicle.max_steering_rate;
  params.mpc.max_speed = vehicle.max_speed;
  params.mpc.limits = SpeedProfileParamsOf(vehicle);
  params.pure_pursuit.wheelbase = vehicle.Wheelbase();
  params.pure_pursuit.max_steering = vehicle.max_steering_angle;
  params.selector.pause_scans = state.pause_scans;
  params.selector.optimized_gate = state.optimized_gate;
  params.selector.use_optimized = state.strategy == "paper";
  params.lanes.speed_scale = state.speed_scale;
  params.lanes.grip_scale = state.grip_scale;
  if (state.latency == "measured") {
    params.perception_latency = -1.0;
  } else {
    try {
      std::size_t used = 0;
      params.perception_latency = std::stod(state.latency, &used);
      if (used != state.latency.size() || params.perception_latency < 0.0) throw std::exception();
    } catch (const std::exception&) {
      throw InputError(fmt::format("--perception-latency '{}': expected seconds >= 0 or 'measured'",
                                   state.latency));
    }
  }
  if (std::string error = Validate(params); !error.empty()) throw InputError(error);

  const StackLanes lanes =
      BuildStackLanes(loaded.track, SpeedProfileParamsOf(vehicle), vehicle.width, params);
  Scenario alone = loaded.scenario;
  alone.npcs.clear();
  const RaceRun free_lap =
      RunOnce(loaded, alone, lanes, params, state.lidar, state.no_npcs ? state.trace : "");
  const RaceRun race =
      state.no_npcs ? free_lap
                    : RunOnce(loaded, loaded.scenario, lanes, params, state.lidar, state.trace);
  const RaceScore& score = race.result.score;
  const double free_time = free_lap.result.score.time;

  nlohmann::ordered_json j = ScoreJson(score);
  j["freeLapTime"] = free_lap.result.score.has_finished ? free_time : 0.0;
  j["timeOverFreeLap"] = free_lap.result.score.has_finished ? score.time / free_time : 0.0;
  j["scenario"] = loaded.scenario.name;
  j["strategy"] = state.strategy;
  j["controller"] = state.controller;
  j["lidar"] = state.lidar;
  j["perception"] = {{"latency", LatencyJson(race.perception)},
                     {"latencyMode", state.latency == "measured" ? "measured" : "fixed"},
                     {"scans", race.perception.samples},
                     {"laneSwitches", race.switches},
                     {"blockedScans", race.blocked_scans}};
  j["control"] = {{"controller", state.controller},
                  {"solver", state.controller == "mpc" ? state.solver : "none"},
                  {"latency", LatencyJson(race.control)},
                  {"meanQpIterations", race.mean_qp_iterations},
                  {"qpNotConverged", race.qp_not_converged}};
  j["racelineSolveTime"] = lanes.raceline_solve_time;
  j["simTime"] = race.result.sim_time;
  j["wallTime"] = race.wall + (state.no_npcs ? 0.0 : free_lap.wall);
  if (state.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  fmt::print("{} with the {} stack ({}, {} LiDAR){}\n", loaded.scenario.name, state.strategy,
             state.controller, state.lidar, state.no_npcs ? ", no NPCs" : "");
  PrintScoreTable(score);
  if (free_lap.result.score.has_finished) {
    fmt::print("free lap     {:.4f} s (the same car and stack alone); race / free lap = {:.4f}\n",
               free_time, score.time / free_time);
  } else {
    fmt::print("free lap     did not finish\n");
  }
  fmt::print(
      "perception   {} scans, latency mean {:.1f} ms, p99 {:.1f} ms ({}); {} lane switches, "
      "{} blocked scans\n",
      race.perception.samples, 1e3 * race.perception.mean, 1e3 * race.perception.p99,
      state.latency == "measured" ? "measured" : "fixed", race.switches, race.blocked_scans);
  fmt::print("control      {} steps, {} compute mean {:.1f} us, p99 {:.1f} us{}\n",
             race.control.samples, state.controller, 1e6 * race.control.mean,
             1e6 * race.control.p99,
             state.controller == "mpc" ? fmt::format(", {:.1f} QP iterations, {} not converged",
                                                     race.mean_qp_iterations, race.qp_not_converged)
                                       : "");
  fmt::print("wall         {:.2f} s for {:.1f} s simulated (race and free lap)\n",
             j["wallTime"].get<double>(),
             race.result.sim_time + (state.no_npcs ? 0.0 : free_lap.result.sim_time));
  return 0;
}

}  // namespace

Command AddRaceCommand(CLI::App& app) {
  auto state = std::make_shared<RaceState>();
  CLI::App* cmd = app.add_subcommand(
      "race",
      "Race a scenario with the full stack: LiDAR → ray-ground filter, crop box, lane occupancy → "
      "lane-switch state machine → trajectory publisher → MPC; also runs the free lap (the same "
      "car and stack alone) and prints both");
  cmd->add_option("--scenario", state->scenario,
                  "built-in scenario name or a scenario YAML file (default aichallenge2021-train)");
  cmd->add_option("--strategy", state->strategy,
                  "paper: the three lanes and the optimized line (default); lanes: the three "
                  "lanes only")
      ->check(CLI::IsMember({"paper", "lanes"}));
  cmd->add_option("--controller", state->controller, "mpc (default) or pure-pursuit")
      ->check(CLI::IsMember({"mpc", "pure-pursuit"}));
  cmd->add_option("--mpc-solver", state->solver,
                  "constrained (box on a, steering, steering rate, speed; ADMM; default) or "
                  "unconstrained (Cholesky, clipped)")
      ->check(CLI::IsMember({"constrained", "unconstrained"}));
  cmd->add_option("--mpc-weights", state->weights,
                  "paper (position, heading -25 %, speed x20; default) or baseline")
      ->check(CLI::IsMember({"paper", "baseline"}));
  cmd->add_option("--lidar", state->lidar, "LiDAR preset (default competition)")
      ->check(CLI::IsMember(LidarPresetNames()));
  cmd->add_option("--perception-latency", state->latency,
                  "seconds from a scan to the planner (default 0.02, the paper's lane occupancy; "
                  "0.7 replays its clustering), or 'measured' (compute time; not repeatable)");
  cmd->add_option("--pause-scans", state->pause_scans,
                  "scans without a second switch after a switch (default 10, the winning code; "
                  "the paper's 10 s is 100)")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--optimized-gate", state->optimized_gate,
                  "seconds from the start before the optimized line may be used (default 25)")
      ->check(CLI::Range(0.0, 300.0));
  cmd->add_option("--grip-scale", state->grip_scale,
                  "plan each line's speed profile with the tires' friction times this (default "
                  "0.8: the point-mass profile overestimates the simulated car's cornering)")
      ->check(CLI::Range(0.3, 1.5));
  cmd->add_option("--speed-scale", state->speed_scale,
                  "planned speed = this x each line's speed profile (default 1)")
      ->check(CLI::Range(0.3, 1.2));
  cmd->add_flag("--no-npcs", state->no_npcs, "the free lap alone");
  cmd->add_option("--trace", state->trace,
                  "write the ego every 0.1 s to this CSV: t,x,y,yaw,vx,vy,yaw_rate,steering,s,d,"
                  "lane,cmd_steering,cmd_accel (base_link, map frame, SI)");
  cmd->add_flag("--json", state->json,
                "print JSON: the score keys of `sim`, freeLapTime, timeOverFreeLap, perception "
                "and control objects");
  return {cmd, [state]() { return Run(*state); }};
}

}  // namespace slipstream::cli
