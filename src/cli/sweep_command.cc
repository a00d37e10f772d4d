// `slipstream sweep`: every (parameter set, strategy, scenario) race into a SQLite database
// (race/sweep.h runs it), with progress on stderr. `sweep report` is sweep_report_command.cc's.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>

#include "cli/commands.h"
#include "common/input_error.h"
#include "race/sweep.h"

namespace slipstream::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnStopSignal(int signal_number) {
  g_stop.store(true);
  std::signal(signal_number, SIG_DFL);
}

std::string Duration(double seconds) {
  const auto s = static_cast<long>(std::lround(std::max(0.0, seconds)));
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s / 60) % 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

// Progress on stderr: a bar redrawn in place on a terminal, a line per tenth otherwise.
class Progress {
 public:
  Progress() : tty_(isatty(2) != 0), start_(std::chrono::steady_clock::now()) {}
  void Update(std::size_t done, std::size_t total, std::size_t running) {
    if (total == 0) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const std::string eta =
        done > 0 ? Duration(elapsed / static_cast<double>(done) * static_cast<double>(total - done))
                 : "?";
    if (tty_) {
      const std::size_t width = 30, filled = width * done / total;
      fmt::print(stderr, "\r[{}{}] {}/{} races, {} running here, ETA {}   ",
                 std::string(filled, '#'), std::string(width - filled, '.'), done, total, running,
                 eta);
      if (done == total) fmt::print(stderr, "\n");
    } else if (done * 10 / total != last_tenth_ || done == total) {
      last_tenth_ = done * 10 / total;
      fmt::print(stderr, "sweep: {}/{} races done, ETA {}\n", done, total, eta);
    }
  }

 private:
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::size_t last_tenth_ = 0;
};

int Run(SweepOptions options) {
  Progress progress;
  options.on_progress = [&](std::size_t done, std::size_t total, std::size_t running) {
    progress.Update(done, total, running);
  };
  g_stop.store(false);
  options.stop_requested = [] { return g_stop.load(); };
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  const SweepSummary s = RunSweep(options);
  if (!s.coordinator) return 0;
  fmt::print(
      "sweep: {} races in {} ({} scenarios x {} strategy/parameter sets); {} already done, {} "
      "claimed by another sweep, {} run now: {} stored, {} failed{}\n",
      s.races, options.db, s.scenarios, s.races / std::max<std::size_t>(1, s.scenarios),
      s.finished_before, s.claimed_elsewhere, s.run, s.stored, s.failed,
      s.mpi ? fmt::format(" ({} MPI ranks x --jobs {})", s.ranks, s.jobs)
            : fmt::format(" (--jobs {})", s.jobs));
  if (s.run > 0) {
    fmt::print("sweep: wall {:.1f} s, {:.1f} races per minute\n", s.wall,
               60.0 * static_cast<double>(s.run) / s.wall);
  }
  if (s.failed_before > 0) {
    fmt::print(
        "sweep: {} races stored as errors by an earlier run were skipped (--retry-errors "
        "runs them again)\n",
        s.failed_before);
  }
  if (!s.first_failure.empty()) {
    fmt::print(stderr,
               "sweep: first failure: {}\nsweep: every failure is a row of the database's errors "
               "table (`sweep report` lists them)\n",
               s.first_failure);
  }
  if (s.interrupted) {
    fmt::print(stderr,
               "sweep: interrupted with {} races left; run the same command again to finish "
               "them\n",
               s.left);
    return 130;
  }
  return s.failed > 0 ? 1 : 0;
}

}  // namespace

Command AddSweepCommand(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Race every (scenario, strategy, parameter set) into a SQLite database, J races at a time; "
      "resumable (rerun the same command after a kill), several sweeps may share one database, "
      "and under `mpirun -np K` the races are split across the ranks. `sweep report` summarizes");
  cmd->add_option("--generate", options->generate,
                  "race N generated scenarios (`scenario generate`), seeds S .. S+N-1");
  cmd->add_option("--seed", options->seed, "first seed of --generate (default 1)");
  cmd->add_option("--scenarios", options->scenarios_dir,
                  "race every .yaml scenario file in this directory instead");
  cmd->add_option("--strategy", options->strategies,
                  "comma-separated strategies (paper, lanes, predictive), each set raced with "
                  "each; default: each set's own (paper for the defaults, predictive for "
                  "preset=slipstream)")
      ->delimiter(',');
  cmd->add_option("--set", options->sets,
                  "a parameter set: comma-separated PATH=VALUE config keys (docs/config.md), "
                  "e.g. --set planning.lines.grip_scale=0.87,planning.selector.pause_scans=20, "
                  "and preset=NAME or config=FILE for the config they change (default: the "
                  "paper's stack); repeat for several sets; none: the defaults");
  cmd->add_option("--jobs", options->jobs, "races at once (default: the number of cores)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--db", options->db, "the SQLite results database (created)");
  cmd->add_flag("--retry-errors", options->retry_errors,
                "run again the races an earlier sweep stored as errors (crashed, timed out, "
                "exited non-zero, printed no result); by default they are skipped");
  cmd->add_option("--race-timeout", options->race_timeout,
                  "s a race may run before it is killed and stored as an error (0: no limit)")
      ->capture_default_str();
  cmd->add_option("--race-exe", options->race_exe,
                  "the executable that runs each race as `EXE race ... --json`, a process per "
                  "race (default: this slipstream, through its workers)");
  cmd->add_option("--races-per-worker", options->races_per_worker,
                  "races a worker process runs before a fresh one replaces it (workers stay up "
                  "between races: no process start per race); 0: a `slipstream race` process "
                  "per race, as with --race-exe. The rows are the same")
      ->capture_default_str();
  cmd->add_flag("--no-cache", options->no_cache,
                "run every race's free lap and lines (by default races sharing a track, start, "
                "car and config share them, kept in DB.cache/)");
  Command report = AddSweepReportCommand(*cmd);
  return {cmd, [options, report] { return report.app->parsed() ? report.run() : Run(*options); }};
}

}  // namespace slipstream::cli
