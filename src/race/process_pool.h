#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace slipstream {

/// Bytes of each stream of a child (or a worker's job) that are kept: beyond them a child's output
/// is drained and discarded, so that one printing without end neither blocks on a full pipe nor
/// fills the sweep's memory.
inline constexpr std::size_t kProcessOutputKept = 16u << 20;

/// What a child process left: its exit status (128 + the signal that killed it) and what it
/// printed (each stream's first kProcessOutputKept bytes; a race's JSON is a few KB).
struct ProcessResult {
  int status = -1;
  int signal = 0;          ///< the signal that ended it, 0 when it exited
  bool timed_out = false;  ///< killed (SIGKILL) after the pool's timeout
  double wall = 0.0;       ///< s from start to end
  std::string out, err;
};

struct ProcessPoolOptions {
  int parallel = 1;      ///< children at once
  double timeout = 0.0;  ///< s a child may run before it is killed; 0: no limit
};

/// Hooks of RunProcesses.
struct ProcessPoolHooks {
  /// A child has ended; false stops the pool (the children still running are killed).
  std::function<bool(std::size_t job, const ProcessResult& result)> on_result;
  /// Called between waits (at most every 50 ms): an MPI rank receives its peers' results here.
  std::function<void()> poll;
  /// Asked before each start: true stops the pool and kills the children running (Ctrl-C).
  std::function<bool()> stop;
  /// How many children run now, after each change.
  std::function<void(std::size_t running)> on_running;
};

/// Runs `exe` with `args[job]` for each job in `jobs`, `options.parallel` at a time, both pipes of
/// each child drained as they fill; a child that outlives `options.timeout` is killed.
void RunProcesses(const std::string& exe, const std::vector<std::vector<std::string>>& args,
                  const std::vector<std::size_t>& jobs, const ProcessPoolOptions& options,
                  const ProcessPoolHooks& hooks);

/// Runs `exe args` to its end (or `timeout` s, 0: no limit).
ProcessResult RunProcess(const std::string& exe, const std::vector<std::string>& args,
                         double timeout = 0.0);

/// This machine's host name (a claim's pid is checked on it).
std::string HostName();

/// This executable's path (/proc/self/exe), for children of the same build.
std::string SelfExecutable();

}  // namespace slipstream
