#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bench/bench_registry.h"
#include "cli/commands.h"
#include "common/input_error.h"

namespace slipstream::cli {
namespace {

struct BenchState {
  std::vector<std::string> names;
  bool json = false;
  bool list = false;
  bench::BenchOptions options;
};

std::string Human(double seconds) {
  if (seconds < 1e-6) return fmt::format("{:.1f} ns", seconds * 1e9);
  if (seconds < 1e-3) return fmt::format("{:.2f} us", seconds * 1e6);
  if (seconds < 1.0) return fmt::format("{:.2f} ms", seconds * 1e3);
  return fmt::format("{:.3f} s", seconds);
}

int Run(BenchState& state) {
  const std::vector<bench::BenchmarkCase> cases = bench::AllBenchmarks();
  if (state.list) {
    for (const auto& c : cases) fmt::print("{:32} {}\n", c.name, c.description);
    return 0;
  }
  for (const std::string& name : state.names) {
    const bool known = std::any_of(cases.begin(), cases.end(),
                                   [&](const auto& c) { return c.name.rfind(name, 0) == 0; });
    if (!known)
      throw InputError(
          fmt::format("bench: no benchmark named '{}' (see slipstream bench --list)", name));
  }
  state.options.filters = state.names;
  if (!state.json)
    fmt::print(stderr, "running benchmarks ({} repetitions each)...\n", state.options.repetitions);
  const auto results = bench::RunBenchmarks(cases, state.options);
  if (state.json) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& r : results) {
      nlohmann::ordered_json j;
      j["name"] = r.name;
      j["median"] = r.median;
      j["unit"] = "s";
      j["min"] = r.min;
      j["max"] = r.max;
      j["repetitions"] = r.repetitions;
      j["iterations"] = r.iterations;
      if (!r.baseline.empty()) {
        j["baseline"] = r.baseline;
        if (r.ratio > 0.0) j["ratio"] = r.ratio;
      }
      for (const auto& [key, value] : r.counters) j[key] = value;
      list.push_back(j);
    }
    std::cout << nlohmann::ordered_json{{"benchmarks", list}}.dump(2) << "\n";
    return 0;
  }
  std::size_t width = 32;
  for (const auto& r : results) width = std::max(width, r.name.size());
  fmt::print("{:{}} {:>12} {:>12} {:>10}  {}\n", "benchmark", width, "median", "min", "ratio",
             "baseline");
  for (const auto& r : results) {
    fmt::print("{:{}} {:>12} {:>12} {:>10}  {}\n", r.name, width, Human(r.median), Human(r.min),
               r.ratio > 0.0 ? fmt::format("{:.1f}x", r.ratio) : "", r.baseline);
  }
  return 0;
}

}  // namespace

Command AddBenchCommand(CLI::App& app) {
  auto state = std::make_shared<BenchState>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Run the registered benchmarks. Each timing is the median of repeated runs after a warm-up; "
      "a benchmark with a baseline reports ratio = baseline median / its median, both measured in "
      "this run");
  cmd->add_option("names", state->names,
                  "benchmark name prefixes, e.g. track/frenet (default: all)");
  cmd->add_flag("--json", state->json,
                "print {\"benchmarks\": [{name, median, unit, baseline, ratio, ...}]}");
  cmd->add_flag("--list", state->list, "list the benchmarks and exit");
  cmd->add_option("--repetitions", state->options.repetitions,
                  "timed repetitions per benchmark (default 7)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--min-time", state->options.min_time, "seconds per repetition (default 0.1)")
      ->check(CLI::Range(0.001, 60.0));
  return {cmd, [state]() { return Run(*state); }};
}

}  // namespace slipstream::cli
