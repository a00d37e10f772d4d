// The MPC's solve per control step, N = 30 and 50: constrained (ADMM, warm-started) and
// unconstrained (Cholesky), against the explicit-inverse formulation (dense prediction matrices,
// dense products, U = −H⁻¹ f; Autoware.AI's "unconstraint" solver) in the same run. The problem:
// the AV-21 at 40 m/s, 1.5 m off a 250 m arc, 0.05 rad of heading error, as in a lane change.
#include <cmath>

#include "bench/bench_registry.h"
#include "control/mpc.h"

namespace slipstream::bench {
namespace {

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

msgs::Odometry Ego() {
  msgs::Odometry o;
  o.x = 0.5;
  o.y = -1.5;
  o.yaw = -0.05;
  o.linear_x = 40.0;
  return o;
}

void Solve(benchmark::State& state, int horizon, MpcSolver solver) {
  MpcParams params;
  params.horizon = horizon;
  params.solver = solver;
  MpcController mpc(params);
  const msgs::Trajectory trajectory = Arc();
  const msgs::Odometry ego = Ego();
  double build = 0.0, solve = 0.0, iterations = 0.0;
  long long n = 0;
  for (auto _ : state) {
    const MpcResult r = mpc.Control(ego, trajectory, 0.01);
    benchmark::DoNotOptimize(r.command);
    build += r.build_time;
    solve += r.solve_time;
    iterations += r.qp_iterations;
    ++n;
  }
  state.counters["build_us"] = 1e6 * build / static_cast<double>(n);
  state.counters["qp_us"] = 1e6 * solve / static_cast<double>(n);
  state.counters["qp_iterations"] = iterations / static_cast<double>(n);
}

void ExplicitInverse(benchmark::State& state, int horizon) {
  MpcParams params;
  params.horizon = horizon;
  params.solver = MpcSolver::kUnconstrained;
  MpcController mpc(params);
  const msgs::Trajectory trajectory = Arc();
  const msgs::Odometry ego = Ego();
  for (auto _ : state) {
    // The same linearization, then the dense build and the inverse.
    mpc.Control(ego, trajectory, 0.01);
    benchmark::DoNotOptimize(mpc.ReferenceExplicitInverse().data());
  }
}

}  // namespace

void RegisterMpcBenchmarks(std::vector<BenchmarkCase>& cases) {
  for (const int n : {30, 50}) {
    const std::string base = "mpc/n" + std::to_string(n);
    cases.push_back({base + "/constrained", base + "/explicit-inverse",
                     "box on a, steering, steering rate and speed; ADMM warm-started",
                     [n](benchmark::State& s) { Solve(s, n, MpcSolver::kConstrained); }});
    cases.push_back({base + "/unconstrained", base + "/explicit-inverse",
                     "Cholesky of the condensed Hessian",
                     [n](benchmark::State& s) { Solve(s, n, MpcSolver::kUnconstrained); }});
    cases.push_back({base + "/explicit-inverse", "",
                     "our linearization + the dense build and U = -H^-1 f",
                     [n](benchmark::State& s) { ExplicitInverse(s, n); }});
  }
}

}  // namespace slipstream::bench
