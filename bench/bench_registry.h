#pragma once

#include <benchmark/benchmark.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace slipstream::bench {

/// One benchmark that `slipstream bench` can run. `fn` is a Google Benchmark body (loop over
/// `state`); `baseline` names another case whose median, measured in the same process, divides into
/// this one's to give `ratio` (how many times faster this is).
struct BenchmarkCase {
  std::string name;      ///< "module/what/variant", e.g. "track/frenet/hinted"
  std::string baseline;  ///< empty when none
  std::string description;
  std::function<void(benchmark::State&)> fn;
};

/// Every module's benchmarks, in a stable order. Each module adds its own in a Register* function.
std::vector<BenchmarkCase> AllBenchmarks();
void RegisterTrackBenchmarks(std::vector<BenchmarkCase>& cases);
void RegisterSimBenchmarks(std::vector<BenchmarkCase>& cases);
void RegisterLidarBenchmarks(std::vector<BenchmarkCase>& cases);
void RegisterPerceptionBenchmarks(std::vector<BenchmarkCase>& cases);
void RegisterRacelineBenchmarks(std::vector<BenchmarkCase>& cases);
void RegisterMpcBenchmarks(std::vector<BenchmarkCase>& cases);
void RegisterPlannerBenchmarks(std::vector<BenchmarkCase>& cases);
void RegisterDdsBenchmarks(std::vector<BenchmarkCase>& cases);

struct BenchOptions {
  std::vector<std::string> filters;  ///< name prefixes; empty = all
  int repetitions = 7;               ///< timed repetitions; the median is reported
  double min_time = 0.1;             ///< seconds per repetition
  double warmup_time = 0.05;         ///< seconds of untimed warm-up before the repetitions
};

struct BenchResult {
  std::string name;
  std::string baseline;
  double median = 0.0;  ///< seconds per iteration
  double min = 0.0;
  double max = 0.0;
  int repetitions = 0;
  long long iterations = 0;  ///< per repetition
  double ratio = 0.0;        ///< baseline median / median; 0 when the baseline did not run
  std::map<std::string, double> counters;  ///< rates (per second) and other figures, medians
};

/// Runs the selected cases (and the baselines they name, so every ratio is measured in this run).
std::vector<BenchResult> RunBenchmarks(const std::vector<BenchmarkCase>& cases,
                                       const BenchOptions& options);

}  // namespace slipstream::bench
