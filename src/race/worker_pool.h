#pragma once

#include <functional>
#include <string>
#include <vector>

#include "race/process_pool.h"

namespace slipstream {

/// Worker processes that stay up between jobs: a sweep's races without a process start (the
/// executable's loading and linking, its first page faults) per race. Each job still runs in a
/// process apart from the sweep, so a job that crashes, exits or hangs ends as that job's
/// ProcessResult and its worker is replaced; the other jobs go on.
///
/// The protocol, on the worker's standard streams (one line each way per job):
///   to the worker (stdin):  OUT_FILE \t ERR_FILE \t ARG_1 \t ... \t ARG_N \n
///   from it (stdout):       done STATUS \n
/// The worker runs the command ARG_1 ... ARG_N with its stdout written to OUT_FILE and its stderr
/// to ERR_FILE (truncated first), then answers with the command's exit status. At the end of its
/// stdin it exits 0. Arguments hold neither tabs nor newlines (RunWorkers refuses them).
struct WorkerPoolOptions {
  int parallel = 1;      ///< workers at once
  double timeout = 0.0;  ///< s a job may run before its worker is killed; 0: no limit
  /// Jobs a worker runs before it is replaced by a fresh one (bounds what one job's leak or a
  /// fragmented heap can cost the next); at least 1.
  int jobs_per_worker = 50;
  /// An existing directory for the jobs' output files and the workers' own stderr (kept only
  /// while they run).
  std::string scratch_dir;
};

/// Runs `args[job]` for each job in `jobs` through workers started as `exe worker_args`,
/// `options.parallel` at a time. The hooks are RunProcesses': `on_result` gets the job's exit
/// status, its stdout and stderr (each kept to 16 MiB) and its wall time; a job whose worker died
/// gets the worker's end (128 + signal, or its exit status), a job past the timeout `timed_out`
/// with what it had written. Throws std::invalid_argument for an argument with a tab or newline.
void RunWorkers(const std::string& exe, const std::vector<std::string>& worker_args,
                const std::vector<std::vector<std::string>>& args,
                const std::vector<std::size_t>& jobs, const WorkerPoolOptions& options,
                const ProcessPoolHooks& hooks);

/// The worker's side of the protocol: reads jobs from `in_fd` until its end, runs each with
/// `run(args)` (fd 1 and 2 redirected to the job's files for its duration, every stdio stream
/// flushed after) and writes `done STATUS` to `control_fd`. Returns 0 at the end of input, 2 for a
/// line that is not a job (after saying so on stderr).
int ServeWorkerJobs(int in_fd, int control_fd,
                    const std::function<int(const std::vector<std::string>&)>& run);

}  // namespace slipstream
