#include "bench/bench_registry.h"

#include <algorithm>
#include <set>

#include "common/statistics.h"

namespace slipstream::bench {
namespace {

// Collects every repetition of every benchmark; prints nothing (the CLI prints the table).
class CollectingReporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
      const double seconds =
          run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
      Sample& sample = samples[run.run_name.function_name];
      sample.seconds.push_back(seconds);
      sample.iterations = static_cast<long long>(run.iterations);
      for (const auto& [key, counter] : run.counters) sample.counters[key].push_back(counter.value);
    }
  }
  struct Sample {
    std::vector<double> seconds;
    long long iterations = 0;
    std::map<std::string, std::vector<double>> counters;
  };
  std::map<std::string, Sample> samples;
};

}  // namespace

std::vector<BenchmarkCase> AllBenchmarks() {
  std::vector<BenchmarkCase> cases;
  RegisterTrackBenchmarks(cases);
  RegisterSimBenchmarks(cases);
  RegisterLidarBenchmarks(cases);
  RegisterPerceptionBenchmarks(cases);
  RegisterRacelineBenchmarks(cases);
  RegisterMpcBenchmarks(cases);
  RegisterPlannerBenchmarks(cases);
  RegisterDdsBenchmarks(cases);
  return cases;
}

std::vector<BenchResult> RunBenchmarks(const std::vector<BenchmarkCase>& cases,
                                       const BenchOptions& options) {
  const auto selected = [&](const std::string& name) {
    if (options.filters.empty()) return true;
    return std::any_of(options.filters.begin(), options.filters.end(),
                       [&](const std::string& f) { return name.rfind(f, 0) == 0; });
  };
  std::set<std::string> to_run;
  for (const BenchmarkCase& c : cases) {
    if (!selected(c.name)) continue;
    to_run.insert(c.name);
    if (!c.baseline.empty()) to_run.insert(c.baseline);
  }

  benchmark::ClearRegisteredBenchmarks();
  for (const BenchmarkCase& c : cases) {
    if (!to_run.count(c.name)) continue;
    benchmark::RegisterBenchmark(c.name.c_str(),
                                 [fn = c.fn](benchmark::State& state) { fn(state); })
        ->Repetitions(options.repetitions)
        ->MinTime(options.min_time)
        ->MinWarmUpTime(options.warmup_time)
        ->UseRealTime();
  }
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::ClearRegisteredBenchmarks();

  std::vector<BenchResult> results;
  for (const BenchmarkCase& c : cases) {
    const auto it = reporter.samples.find(c.name);
    if (it == reporter.samples.end() || it->second.seconds.empty()) continue;
    BenchResult r;
    r.name = c.name;
    r.baseline = c.baseline;
    r.median = Median(it->second.seconds);
    r.min = *std::min_element(it->second.seconds.begin(), it->second.seconds.end());
    r.max = *std::max_element(it->second.seconds.begin(), it->second.seconds.end());
    r.repetitions = static_cast<int>(it->second.seconds.size());
    r.iterations = it->second.iterations;
    for (const auto& [key, values] : it->second.counters) r.counters[key] = Median(values);
    results.push_back(std::move(r));
  }
  for (BenchResult& r : results) {
    if (r.baseline.empty()) continue;
    for (const BenchResult& b : results) {
      if (b.name == r.baseline && r.median > 0.0) r.ratio = b.median / r.median;
    }
  }
  return results;
}

}  // namespace slipstream::bench
