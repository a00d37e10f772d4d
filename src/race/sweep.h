#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace slipstream {

/// What `slipstream sweep` races: every (parameter set, strategy, scenario).
struct SweepOptions {
  int generate = 0;  ///< N generated scenarios, seeds seed .. seed + N − 1
  std::uint64_t seed = 1;
  std::string scenarios_dir;  ///< or every .yaml scenario in this directory
  /// Each set raced with each of these planning.strategy values; none: with the strategy its own
  /// config names (the paper's for the defaults, the predictive one for preset=slipstream).
  std::vector<std::string> strategies;
  /// Parameter sets, each "PATH=VALUE,PATH=VALUE" of config keys (docs/config.md), and
  /// preset=NAME or config=FILE for the config they change (default: the paper's stack). None:
  /// one set, the defaults.
  std::vector<std::string> sets;
  int jobs = 0;           ///< races at once (0: the number of cores)
  std::string db;         ///< the SQLite results database
  bool no_cache = false;  ///< run every race's free lap and lines (default: DB.cache/)
  /// Races stored as errors are skipped unless this is set; then only they (and races not yet
  /// run) are run.
  bool retry_errors = false;
  /// s a race may take before it is killed and stored as an error; 0: no limit.
  double race_timeout = 600.0;
  /// The executable that runs each race (`EXE race ... --json`, a process per race); empty: this
  /// one, through workers.
  std::string race_exe;
  /// Races a worker process (`slipstream sweep-worker`, race/worker_pool.h) runs before a fresh
  /// one replaces it; 0: a `slipstream race` process per race, as with race_exe. The rows are the
  /// same either way (a race runs from its own command line in both).
  int races_per_worker = 50;
  /// Progress: races done and pending, and running here (rank 0 only).
  std::function<void(std::size_t done, std::size_t total, std::size_t running)> on_progress;
  std::function<bool()> stop_requested;  ///< Ctrl-C: finish no more races
};

/// What a sweep did (rank 0's view; the other ranks' summary has `coordinator` false).
struct SweepSummary {
  bool coordinator = true;
  std::size_t races = 0, scenarios = 0;
  std::size_t finished_before = 0, claimed_elsewhere = 0;
  std::size_t failed_before = 0;  ///< stored as errors by an earlier sweep, skipped
  std::size_t run = 0, stored = 0;
  std::size_t failed = 0;  ///< run now and stored as errors
  std::size_t left = 0;    ///< pending races not run (interrupted)
  double wall = 0.0;       ///< s for the races run now
  bool interrupted = false;
  int ranks = 1, jobs = 1;
  bool mpi = false;
  std::string first_failure;  ///< "SCENARIO (STRATEGY): WHAT" of the first error stored now
};

/// Runs the sweep: each race the command line `slipstream race --config FILE --json` (its
/// effective config written as a file) in a worker process, J at a time, into the database (a row
/// per race, resumable and shareable: races finished or claimed by a live sweep are skipped), split
/// across the ranks under mpirun. A race whose child crashes, exits non-zero, outlives the timeout
/// or prints what is not a race's JSON becomes an error row and the sweep goes on. A bad set or
/// strategy is an InputError before any race or database file.
SweepSummary RunSweep(const SweepOptions& options);

}  // namespace slipstream
