// The MPC's solve per control step, N = 30 and 50, constrained (ADMM) and unconstrained
// (Cholesky), against the explicit-inverse formulation (dense prediction matrices, dense products,
// U = −H⁻¹ f; Autoware.AI's "unconstraint" solver) in the same run, on two kinds of problem:
// - race: 20 s of the training race's control steps (t = 20..40 s: the outer lane, the switch to
//   the optimized line, turn 1), replayed in order through one controller, so that each solve is
//   warm-started from the last as in the race (at the wrap-around one solve starts from a stale
//   warm start);
//   (constrained-dynamic: the same steps through the dynamic bicycle model);
// - lane-change: one problem (the AV-21 at 40 m/s, 1.5 m off a 250 m arc, 0.05 rad of heading
//   error) solved cold each time — no warm start, the worst case of the constrained solver.
#include <cmath>
#include <memory>

#include "bench/bench_registry.h"
#include "control/mpc.h"
#include "io/scenario_yaml.h"
#include "race/race_runner.h"
#include "race/vehicle_limits.h"
#include "sim/lidar.h"

namespace slipstream::bench {
namespace {

struct ControlStep {
  msgs::Odometry odometry;
  msgs::Trajectory trajectory;
  double last_steering = 0.0;
};

// The controller's inputs at each control step of the race, as the stack gave them.
class ControlRecorder : public AgentObserver {
 public:
  ControlRecorder(double from, double to) : from_(from), to_(to) {}
  void OnControl(const msgs::Odometry& odometry, const msgs::Trajectory& trajectory,
                 const msgs::ControlCommand& command, const ControlRecord& /*record*/) override {
    if (odometry.stamp >= from_ && odometry.stamp < to_) {
      steps.push_back({odometry, trajectory, last_steering_});
    }
    last_steering_ = command.steering_angle;
  }
  std::vector<ControlStep> steps;

 private:
  double from_, to_, last_steering_ = 0.0;
};

struct RaceProblems {
  MpcParams mpc;  // the race's controller parameters, N = 30
  std::vector<ControlStep> steps;
};

// The race's stack as `slipstream race` runs it (the default config), recording the controller's
// inputs.
const RaceProblems& Race() {
  static const std::unique_ptr<RaceProblems> race = [] {
    auto r = std::make_unique<RaceProblems>();
    const LoadedScenario loaded = LoadScenario("aichallenge2021-train");
    const VehicleParams& vehicle = loaded.scenario.vehicle;
    const RaceConfig config;
    const StackParams params = StackParamsOf(config, vehicle);
    const RaceLines lines = BuildRaceLines(loaded.track, SpeedProfileParamsOf(vehicle),
                                           vehicle.width, config.planning.lines);
    ControlRecorder recorder(20.0, 40.0);
    LidarSimulator lidar(loaded.track, LidarPreset(config.lidar));
    Scenario scenario = loaded.scenario;
    scenario.time_limit = 40.0;
    StackRunHooks hooks;
    hooks.observer = &recorder;
    RunStack(loaded.track, scenario, lines, params, lidar, hooks);
    r->mpc = params.mpc;
    r->steps = std::move(recorder.steps);
    return r;
  }();
  return *race;
}

void Replay(benchmark::State& state, int horizon, MpcSolver solver, bool explicit_inverse,
            MpcModel model = MpcModel::kKinematic) {
  const RaceProblems& race = Race();
  MpcParams params = race.mpc;
  params.horizon = horizon;
  params.solver = solver;
  params.vehicle_model = model;
  MpcController mpc(params);
  double build = 0.0, solve = 0.0, iterations = 0.0;
  long long n = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const ControlStep& step = race.steps[i++ % race.steps.size()];
    const MpcResult r = mpc.Control(step.odometry, step.trajectory, step.last_steering);
    benchmark::DoNotOptimize(r.command);
    if (explicit_inverse) benchmark::DoNotOptimize(mpc.ReferenceExplicitInverse().data());
    build += r.build_time;
    solve += r.solve_time;
    iterations += r.qp_iterations;
    ++n;
  }
  state.counters["steps"] = static_cast<double>(race.steps.size());
  state.counters["build_us"] = 1e6 * build / static_cast<double>(n);
  state.counters["qp_us"] = 1e6 * solve / static_cast<double>(n);
  state.counters["qp_iterations"] = iterations / static_cast<double>(n);
}

msgs::Trajectory Arc() {
  msgs::Trajectory t;
  t.spacing = 1.0;
  const double kappa = 1.0 / 250.0;
  double x = 0.0, y = 0.0, yaw = 0.0;
  for (int i = 0; i < 300; ++i) {
    t.points.push_back({x, y, yaw, kappa, 42.0, 0.0});
    x += std::cos(yaw + 0.5 * kappa);
    y += std::sin(yaw + 0.5 * kappa);
    yaw += kappa;
  }
  return t;
}

msgs::Odometry LaneChangeEgo() {
  msgs::Odometry o;
  o.x = 0.5;
  o.y = -1.5;
  o.yaw = -0.05;
  o.linear_x = 40.0;
  return o;
}

void LaneChange(benchmark::State& state, int horizon, MpcSolver solver, bool explicit_inverse) {
  MpcParams params;
  params.horizon = horizon;
  params.solver = solver;
  MpcController mpc(params);
  const msgs::Trajectory trajectory = Arc();
  const msgs::Odometry ego = LaneChangeEgo();
  double iterations = 0.0;
  long long n = 0;
  for (auto _ : state) {
    mpc.Reset();
    const MpcResult r = mpc.Control(ego, trajectory, 0.01);
    benchmark::DoNotOptimize(r.command);
    if (explicit_inverse) benchmark::DoNotOptimize(mpc.ReferenceExplicitInverse().data());
    iterations += r.qp_iterations;
    ++n;
  }
  state.counters["qp_iterations"] = iterations / static_cast<double>(n);
}

}  // namespace

void RegisterMpcBenchmarks(std::vector<BenchmarkCase>& cases) {
  for (const int n : {30, 50}) {
    const std::string base = "mpc/n" + std::to_string(n);
    const std::string race = base + "/race";
    cases.push_back({race + "/constrained", race + "/explicit-inverse",
                     "training-race steps in order; box on a, steering, steering rate and speed; "
                     "ADMM warm-started from the last step (target N=30: <= 100 us)",
                     [n](benchmark::State& s) { Replay(s, n, MpcSolver::kConstrained, false); }});
    cases.push_back({race + "/constrained-dynamic", race + "/explicit-inverse",
                     "training-race steps; the dynamic bicycle (6 states) instead of the kinematic",
                     [n](benchmark::State& s) {
                       Replay(s, n, MpcSolver::kConstrained, false, MpcModel::kDynamic);
                     }});
    cases.push_back({race + "/unconstrained", race + "/explicit-inverse",
                     "training-race steps; Cholesky of the condensed Hessian",
                     [n](benchmark::State& s) { Replay(s, n, MpcSolver::kUnconstrained, false); }});
    cases.push_back({race + "/explicit-inverse", "",
                     "training-race steps; our linearization + the dense build and U = -H^-1 f",
                     [n](benchmark::State& s) { Replay(s, n, MpcSolver::kUnconstrained, true); }});
    const std::string lane = base + "/lane-change";
    cases.push_back(
        {lane + "/constrained-cold", lane + "/explicit-inverse",
         "one lane-change problem, ADMM from no warm start each time",
         [n](benchmark::State& s) { LaneChange(s, n, MpcSolver::kConstrained, false); }});
    cases.push_back(
        {lane + "/explicit-inverse", "", "one lane-change problem; the dense build and U = -H^-1 f",
         [n](benchmark::State& s) { LaneChange(s, n, MpcSolver::kUnconstrained, true); }});
  }
}

}  // namespace slipstream::bench
