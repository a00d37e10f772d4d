#include "race/sweep.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "common/input_error.h"
#include "common/quoted.h"
#include "common/stable_hash.h"
#include "common/text_file.h"
#include "io/results_db.h"
#include "io/scenario_yaml.h"
#include "race/config_loader.h"
#include "race/process_pool.h"
#include "race/race_summary.h"
#include "race/sweep_mpi.h"
#include "race/worker_pool.h"
#include "sim/scenario_generator.h"
#include "slipstream_version.h"
#include "track/builtin_tracks.h"

namespace slipstream {
namespace {

struct ScenarioJob {
  std::string name, path, hash;
  std::optional<std::int64_t> seed;
};

struct Job {
  const ScenarioJob* scenario = nullptr;
  std::string strategy, params, params_hash, key;
  std::vector<std::string> args;  // of the race child
};

std::string Version() { return "slipstream " SLIPSTREAM_VERSION; }

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

// A parameter set: its canonical text (sorted "key=value,..."), and its config.
struct ParameterSet {
  std::string params;
  RaceConfigBuilder config;
};

ParameterSet ParseSet(const std::string& set) {
  std::map<std::string, std::string> pairs;
  for (const std::string& item : SplitList(set)) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      throw InputError(fmt::format("--set '{}': '{}' is not PATH=VALUE", set, item));
    }
    if (!pairs.emplace(item.substr(0, eq), item.substr(eq + 1)).second) {
      throw InputError(fmt::format("--set '{}': key '{}' given twice", set, item.substr(0, eq)));
    }
  }
  ParameterSet out;
  const std::string origin = fmt::format("--set '{}'", set);
  // The config the set changes first, then its keys.
  for (const char* base : {"preset", "config"}) {
    if (const auto it = pairs.find(base); it != pairs.end()) {
      try {
        out.config.ApplyFile(std::string(base) == "preset" ? "builtin:" + it->second : it->second);
      } catch (const InputError& e) {
        throw InputError(fmt::format("{}: {}", origin, e.what()));
      }
    }
  }
  if (pairs.count("preset") && pairs.count("config")) {
    throw InputError(fmt::format("{}: give preset or config, not both", origin));
  }
  for (const auto& [key, value] : pairs) {
    out.params += (out.params.empty() ? "" : ",") + key + "=" + value;
    if (key == "preset" || key == "config") continue;
    if (key == "planning.strategy") {
      throw InputError(fmt::format("{}: the strategy is the sweep's --strategy", origin));
    }
    out.config.ApplyKey(key, value, origin);
  }
  return out;
}

std::vector<ScenarioJob> Scenarios(const SweepOptions& options, const std::string& temp_dir) {
  std::vector<ScenarioJob> out;
  if (options.generate > 0) {
    const Track& track = BuiltinImsTrack();
    for (int i = 0; i < options.generate; ++i) {
      const auto seed = static_cast<std::int64_t>(options.seed) + i;
      const std::string yaml =
          FormatScenarioYaml(GenerateScenario(track, static_cast<std::uint64_t>(seed)));
      ScenarioJob s;
      s.name = fmt::format("seed {}", seed);
      s.seed = seed;
      s.path = (std::filesystem::path(temp_dir) / fmt::format("seed-{}.yaml", seed)).string();
      s.hash = StableHash(yaml);
      WriteTextFile(s.path, yaml);
      out.push_back(std::move(s));
    }
    return out;
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(options.scenarios_dir, ec)) {
    throw InputError(fmt::format("--scenarios {}: not a directory", options.scenarios_dir));
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(options.scenarios_dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    throw InputError(fmt::format("--scenarios {}: no .yaml scenario files", options.scenarios_dir));
  }
  for (const auto& file : files) {
    ScenarioJob s;
    s.name = file.filename().string();
    s.path = std::filesystem::absolute(file).string();
    s.hash = StableHash(ReadTextFile(s.path));
    out.push_back(std::move(s));
  }
  return out;
}

// Every (set, strategy, scenario), each set and strategy's config checked and written as a file.
std::vector<Job> Jobs(const SweepOptions& options, const std::vector<ScenarioJob>& scenarios,
                      const std::filesystem::path& temp_dir) {
  for (const std::string& s : options.strategies) {
    if (!ValueOf(kStrategyNames, s)) {
      throw InputError(fmt::format("--strategy '{}': expected {}", s, ListNames(kStrategyNames)));
    }
  }
  const std::vector<std::string> sets =
      options.sets.empty() ? std::vector<std::string>{""} : options.sets;
  std::vector<Job> jobs;
  int configs = 0;
  for (const std::string& set : sets) {
    const ParameterSet parsed = ParseSet(set);
    // "": the set's own strategy.
    const std::vector<std::string> strategies =
        options.strategies.empty() ? std::vector<std::string>{""} : options.strategies;
    for (const std::string& axis : strategies) {
      RaceConfigBuilder builder = parsed.config;
      if (!axis.empty()) builder.ApplyKey("planning.strategy", axis, "--strategy " + axis);
      // A bad value's message names the set (or the config file) that gave it.
      const RaceConfig config = builder.Finish();
      const std::string strategy(NameOf(kStrategyNames, config.planning.strategy));
      const std::string file = (temp_dir / fmt::format("config-{}.yaml", configs++)).string();
      WriteTextFile(file, FormatRaceConfig(config));
      for (const ScenarioJob& scenario : scenarios) {
        Job job;
        job.scenario = &scenario;
        job.strategy = strategy;
        job.params = parsed.params;
        job.params_hash = StableHash(parsed.params);
        job.key =
            StableHash(scenario.hash + "|" + strategy + "|" + parsed.params + "|" + Version());
        job.args = {"race", "--scenario", scenario.path, "--config", file, "--json"};
        // Races that share a track, start, car and config share their free lap and lines: the
        // generated scenarios differ in their NPCs only.
        if (!options.no_cache) job.args.insert(job.args.end(), {"--cache", options.db + ".cache"});
        if (options.race_exe.empty() && options.races_per_worker > 0) {
          for (const std::string& a : job.args) {
            if (a.find_first_of("\t\n") != std::string::npos) {
              throw InputError(fmt::format(
                  "sweep: path {} holds a tab or newline, which the workers' protocol cannot "
                  "carry (rename it, or --races-per-worker 0)",
                  QuotedInput(a, 200)));
            }
          }
        }
        jobs.push_back(std::move(job));
      }
    }
  }
  return jobs;
}

// A RaceRow or RaceError with what identifies the job's race filled in.
template <class Race>
Race IdentifiedAs(const Job& job) {
  Race r;
  r.key = job.key;
  r.scenario = job.scenario->name;
  r.scenario_hash = job.scenario->hash;
  r.seed = job.scenario->seed;
  r.strategy = job.strategy;
  r.params = job.params;
  r.params_hash = job.params_hash;
  r.version = Version();
  return r;
}

RaceRow RowOf(const Job& job, const RaceSummary& s, const std::string& runner) {
  RaceRow r = IdentifiedAs<RaceRow>(job);
  r.has_finished = s.score.has_finished;
  r.time = s.score.time;
  r.raw_time = s.score.raw_time;
  r.contact_penalty = s.score.contact_penalty;
  r.track_limit_penalty = s.score.track_limit_penalty;
  r.contacts = s.score.contacts;
  r.overtakes = s.score.overtakes;
  r.npcs = s.score.npcs;
  r.avg_speed = s.score.avg_speed;
  r.peak_speed = s.score.peak_speed;
  r.distance = s.score.distance;
  r.free_lap_time = s.free_lap_finished ? s.free_lap_time : 0.0;
  r.time_over_free_lap = s.TimeOverFreeLap();
  r.wall_time = s.wall_time;
  r.host = runner;
  r.finished_at = UtcNow();
  return r;
}

// The last non-empty line of a child's stderr, shown so that it stays one line.
std::string LastLine(const std::string& text) {
  std::size_t end = text.find_last_not_of("\n\r \t");
  if (end == std::string::npos) return "";
  const std::size_t begin = text.rfind('\n', end);
  const std::size_t from = begin == std::string::npos ? 0 : begin + 1;
  return PrintableInput(std::string_view(text).substr(from, end + 1 - from), 300);
}

// Why a child gave no result: its status, signal or timeout and its last words.
RaceError ErrorOf(const Job& job, const ProcessResult& r, const std::string& unreadable,
                  const std::string& runner, double timeout) {
  RaceError e = IdentifiedAs<RaceError>(job);
  e.exit_status = r.status;
  e.signal = r.signal;
  e.timed_out = r.timed_out;
  const std::string last = LastLine(r.err);
  if (r.timed_out) {
    e.message = fmt::format("killed after the {:g} s race timeout{}", timeout,
                            last.empty() ? "" : "; last stderr line: " + last);
  } else if (!unreadable.empty()) {
    e.message = unreadable;
  } else {
    e.message = last.empty() ? "(nothing on stderr)" : last;
  }
  e.wall_time = r.wall;
  e.host = runner;
  e.failed_at = UtcNow();
  return e;
}

}  // namespace

SweepSummary RunSweep(const SweepOptions& options) {
  if ((options.generate > 0) == !options.scenarios_dir.empty()) {
    throw InputError("sweep: give either --generate N (with --seed S) or --scenarios DIR");
  }
  if (options.generate < 0 || options.generate > 100000) {
    throw InputError("--generate: must be 1..100000 scenarios");
  }
  if (options.db.empty()) throw InputError("sweep: --db FILE is required");
  if (!(options.race_timeout >= 0.0) || !std::isfinite(options.race_timeout)) {
    throw InputError(
        fmt::format("--race-timeout: must be >= 0 s (0: no limit), got {}", options.race_timeout));
  }
  if (options.races_per_worker < 0 || options.races_per_worker > 100000) {
    throw InputError(
        fmt::format("--races-per-worker: must be 0..100000 (0: a process per race), got {}",
                    options.races_per_worker));
  }
  if (!options.race_exe.empty() && access(options.race_exe.c_str(), X_OK) != 0) {
    throw InputError(fmt::format("--race-exe {}: not an executable file", options.race_exe));
  }
  const int parallel = options.jobs > 0
                           ? options.jobs
                           : std::max(1, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
  SweepMpi mpi;
  SweepSummary summary;
  summary.coordinator = mpi.coordinator();
  summary.ranks = mpi.size();
  summary.mpi = mpi.active();
  summary.jobs = parallel;
  const std::string exe = options.race_exe.empty() ? SelfExecutable() : options.race_exe;
  // Generated scenarios and the configs go to a directory of this process's own, removed at the
  // end.
  const std::filesystem::path temp = std::filesystem::temp_directory_path() /
                                     fmt::format("slipstream-sweep-{}-{}", getpid(), mpi.rank());
  std::filesystem::create_directories(temp);
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } cleanup{temp};
  const std::vector<ScenarioJob> scenarios = Scenarios(options, temp.string());
  const std::vector<Job> jobs = Jobs(options, scenarios, temp);
  summary.races = jobs.size();
  summary.scenarios = scenarios.size();

  std::unique_ptr<ResultsDb> db;
  std::optional<std::vector<std::size_t>> claimed;
  std::string coordinator_error;
  const std::string host = HostName();
  if (mpi.coordinator()) try {
      db = std::make_unique<ResultsDb>(options.db);
      claimed.emplace();
      for (std::size_t i = 0; i < jobs.size(); ++i) {
        switch (db->Claim(jobs[i].key, host, getpid(), 6 * 3600.0, options.retry_errors)) {
          case JobState::kFinished:
            ++summary.finished_before;
            break;
          case JobState::kFailed:
            ++summary.failed_before;
            break;
          case JobState::kClaimedByOther:
            ++summary.claimed_elsewhere;
            break;
          default:
            claimed->push_back(i);
        }
      }
    } catch (const std::exception& e) {
      if (!mpi.active()) throw;
      coordinator_error = e.what();
      claimed.reset();
    }
  // Every rank waits for rank 0's list: an error there must reach them rather than leave them
  // waiting.
  const std::optional<std::vector<std::size_t>> pending = mpi.Share(claimed);
  if (!pending) {
    if (mpi.coordinator()) throw InputError(coordinator_error);
    summary.coordinator = false;
    return summary;
  }

  std::size_t done = 0, running_now = 0;
  std::set<std::size_t> unfinished(pending->begin(), pending->end());
  const auto t0 = std::chrono::steady_clock::now();
  const auto progress = [&] {
    if (options.on_progress && mpi.coordinator()) {
      options.on_progress(done, pending->size(), running_now);
    }
  };
  // Rank 0: store a result (its own or a rank's).
  const auto store = [&](std::size_t job, const ProcessResult& r, const std::string& runner) {
    ++done;
    unfinished.erase(job);
    std::string unreadable;
    if (r.status == 0 && !r.timed_out) {
      try {
        summary.stored +=
            db->Insert(RowOf(jobs[job], RaceSummaryFromJson(nlohmann::json::parse(r.out)), runner))
                ? 1
                : 0;
      } catch (const std::exception& e) {
        // A race that exited 0 but printed something else than its JSON.
        unreadable = "unreadable output: " + PrintableInput(e.what(), 200);
      }
    }
    if (r.status != 0 || r.timed_out || !unreadable.empty()) {
      ++summary.failed;
      const RaceError error = ErrorOf(jobs[job], r, unreadable, runner, options.race_timeout);
      db->InsertError(error);
      if (summary.first_failure.empty()) {
        summary.first_failure = fmt::format("{} ({}): {}", jobs[job].scenario->name,
                                            jobs[job].strategy, HowItEnded(error));
      }
    }
    progress();
  };
  progress();
  std::vector<std::vector<std::string>> args;
  for (const Job& job : jobs) args.push_back(job.args);
  ProcessPoolHooks hooks;
  hooks.on_result = [&](std::size_t job, const ProcessResult& r) {
    if (mpi.coordinator()) {
      store(job, r, mpi.Runner());
    } else {
      mpi.Send(job, r);
    }
    return true;
  };
  hooks.poll = [&] { mpi.Receive(store); };
  hooks.stop = options.stop_requested;
  hooks.on_running = [&](std::size_t n) { running_now = n; };
  if (!options.race_exe.empty() || options.races_per_worker == 0) {
    RunProcesses(exe, args, mpi.ShareOf(*pending),
                 {.parallel = parallel, .timeout = options.race_timeout}, hooks);
  } else {
    // Workers that stay up between races: no process start per race (docs/sweep.md).
    RunWorkers(exe, {"sweep-worker"}, args, mpi.ShareOf(*pending),
               {.parallel = parallel,
                .timeout = options.race_timeout,
                .jobs_per_worker = options.races_per_worker,
                .scratch_dir = temp.string()},
               hooks);
  }
  mpi.Finish(store);
  if (!mpi.coordinator()) {
    summary.coordinator = false;
    return summary;
  }
  for (const std::size_t job : unfinished) db->Release(jobs[job].key);
  summary.run = done;
  summary.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summary.interrupted = options.stop_requested && options.stop_requested();
  summary.left = pending->size() - done;
  return summary;
}

}  // namespace slipstream
