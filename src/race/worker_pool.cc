#include "race/worker_pool.h"

#include <errno.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

extern char** environ;

namespace slipstream {
namespace {

using Clock = std::chrono::steady_clock;

struct Worker {
  pid_t pid = -1;
  int in = -1;       // the worker's stdin: jobs go here
  int control = -1;  // its stdout: "done STATUS" comes back here
  std::string pending;
  int served = 0;
  bool busy = false;
  std::size_t job = 0;
  std::string out_file, err_file;
  Clock::time_point start;
};

// A job's output file, its first kProcessOutputKept bytes (sized from the file: a race's JSON is a
// few KB).
std::string ReadKept(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return "";
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<std::size_t>(std::min<std::uintmax_t>(size, kProcessOutputKept)),
                   '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

bool WriteAll(int fd, const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    written += static_cast<std::size_t>(n);
  }
  return true;
}

// The pipes are close-on-exec, so that no worker holds another's stdin open (it would never see
// its end) — posix_spawn's dup2 onto 0 and 1 clears the flag on the worker's own ends.
Worker StartWorker(const std::string& exe, const std::vector<std::string>& worker_args,
                   const std::string& log_file) {
  int in[2], control[2];
  if (pipe2(in, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
  if (pipe2(control, O_CLOEXEC) != 0) {
    close(in[0]);
    close(in[1]);
    throw std::runtime_error("pipe2 failed");
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, control[1], 1);
  posix_spawn_file_actions_addopen(&actions, 2, log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                   0644);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : worker_args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // Its own process group, as RunProcesses' children: a kill reaches what it started, and a
  // terminal's Ctrl-C reaches the sweep only, which stops the workers itself.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  Worker w;
  const int rc = posix_spawn(&w.pid, exe.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  close(in[0]);
  close(control[1]);
  if (rc != 0) {
    close(in[1]);
    close(control[0]);
    throw std::runtime_error(fmt::format("cannot start {}: {}", exe, std::strerror(rc)));
  }
  w.in = in[1];
  w.control = control[0];
  return w;
}

// Waits for a worker that has ended (or is made to by `signal`) and says how it ended.
void Reap(Worker& w, int signal, ProcessResult* result) {
  if (w.in >= 0) close(w.in);
  if (w.control >= 0) close(w.control);
  if (signal != 0) kill(-w.pid, signal);
  int status = 0;
  while (waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (result) {
    result->status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    result->signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  }
  w = Worker{};
}

std::vector<std::string> Split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::size_t from = 0;
  for (;;) {
    const std::size_t at = line.find(separator, from);
    fields.push_back(line.substr(from, at == std::string::npos ? std::string::npos : at - from));
    if (at == std::string::npos) return fields;
    from = at + 1;
  }
}

// Ignores SIGPIPE while it lives: a worker that died between two jobs makes the next write fail
// with EPIPE instead of killing the sweep.
struct IgnoreSigpipe {
  struct sigaction old {};
  IgnoreSigpipe() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ignore, &old);
  }
  ~IgnoreSigpipe() { sigaction(SIGPIPE, &old, nullptr); }
};

}  // namespace

void RunWorkers(const std::string& exe, const std::vector<std::string>& worker_args,
                const std::vector<std::vector<std::string>>& args,
                const std::vector<std::size_t>& jobs, const WorkerPoolOptions& options,
                const ProcessPoolHooks& hooks) {
  for (const std::size_t job : jobs) {
    for (const std::string& a : args.at(job)) {
      if (a.find_first_of("\t\n") != std::string::npos) {
        throw std::invalid_argument(
            fmt::format("worker job argument '{}': holds a tab or newline", a));
      }
    }
  }
  const IgnoreSigpipe ignore_sigpipe;
  const std::filesystem::path scratch = options.scratch_dir;
  const int jobs_per_worker = std::max(1, options.jobs_per_worker);
  std::vector<Worker> workers(static_cast<std::size_t>(std::max(1, options.parallel)));
  std::deque<std::size_t> queue(jobs.begin(), jobs.end());
  int failed_starts = 0, started = 0;
  bool stopping = false;
  const auto busy_count = [&] {
    std::size_t n = 0;
    for (const Worker& w : workers) n += w.busy ? 1 : 0;
    return n;
  };
  // A job's end: its files read (and removed) into the result.
  const auto finish = [&](Worker& w, ProcessResult& r, const std::string& note = "") {
    r.out = ReadKept(w.out_file);
    r.err = ReadKept(w.err_file) + note;
    r.wall = std::chrono::duration<double>(Clock::now() - w.start).count();
    std::error_code ec;
    std::filesystem::remove(w.out_file, ec);
    std::filesystem::remove(w.err_file, ec);
    w.busy = false;
    if (hooks.on_result && !hooks.on_result(w.job, r)) stopping = true;
  };
  // The end of a worker that died or was killed, as its job's result (if it had one).
  const auto lost = [&](Worker& w, int signal, bool timed_out) {
    ProcessResult r;
    Worker ended = w;
    Reap(w, signal, &r);
    r.timed_out = timed_out;
    if (ended.busy) finish(ended, r);
  };
  while (!queue.empty() || busy_count() > 0) {
    if (hooks.stop && hooks.stop()) stopping = true;
    if (stopping) {
      // The end of stdin first: an idle worker exits at once, a racing one after SIGTERM has
      // ended its race.
      for (Worker& w : workers) {
        if (w.pid > 0) Reap(w, SIGTERM, nullptr);
      }
      return;
    }
    for (Worker& w : workers) {
      if (w.busy || queue.empty()) continue;
      if (w.pid > 0 && w.served >= jobs_per_worker) Reap(w, 0, nullptr);  // exits at stdin's end
      if (w.pid < 0) {
        w = StartWorker(exe, worker_args,
                        (scratch / fmt::format("worker-{}.log", started++)).string());
      }
      const std::size_t job = queue.front();
      w.out_file = (scratch / fmt::format("job-{}.out", job)).string();
      w.err_file = (scratch / fmt::format("job-{}.err", job)).string();
      std::string line = w.out_file + "\t" + w.err_file;
      for (const std::string& a : args[job]) line += "\t" + a;
      if (!WriteAll(w.in, line + "\n")) {
        // It died between jobs: a fresh one takes the job, unless none will start at all.
        Reap(w, SIGKILL, nullptr);
        if (++failed_starts > 3) {
          throw std::runtime_error(fmt::format("{}: the workers end before taking a job", exe));
        }
        continue;
      }
      queue.pop_front();
      w.busy = true;
      w.job = job;
      w.start = Clock::now();
      ++w.served;
    }
    if (hooks.on_running) hooks.on_running(busy_count());
    std::vector<pollfd> fds;
    for (const Worker& w : workers) {
      fds.push_back({w.control, static_cast<short>(w.control >= 0 ? POLLIN : 0), 0});
    }
    poll(fds.data(), fds.size(), 50);
    if (hooks.poll) hooks.poll();
    char buf[4096];
    for (std::size_t i = 0; i < workers.size(); ++i) {
      Worker& w = workers[i];
      if (w.pid > 0 && (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
        const ssize_t n = read(w.control, buf, sizeof(buf));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          lost(w, 0, false);
          continue;
        }
        w.pending.append(buf, static_cast<std::size_t>(n));
        for (std::size_t nl; (nl = w.pending.find('\n')) != std::string::npos;) {
          const std::string line = w.pending.substr(0, nl);
          w.pending.erase(0, nl + 1);
          const std::vector<std::string> f = Split(line, ' ');
          char* end = nullptr;
          const long status = f.size() == 2 ? std::strtol(f[1].c_str(), &end, 10) : -1;
          if (!w.busy || f[0] != "done" || end == nullptr || *end != '\0') {
            // Not the protocol: the worker cannot be trusted with another job.
            Worker ended = w;
            Reap(w, SIGKILL, nullptr);
            if (ended.busy) {
              ProcessResult r;
              r.status = 1;
              finish(ended, r, fmt::format("worker: unexpected line '{}'\n", line));
            }
            break;
          }
          ProcessResult r;
          r.status = static_cast<int>(status);
          finish(w, r);
        }
      }
      if (w.busy && options.timeout > 0.0 &&
          std::chrono::duration<double>(Clock::now() - w.start).count() > options.timeout) {
        lost(w, SIGKILL, true);
      }
    }
  }
  for (Worker& w : workers) {
    if (w.pid > 0) Reap(w, 0, nullptr);
  }
}

int ServeWorkerJobs(int in_fd, int control_fd,
                    const std::function<int(const std::vector<std::string>&)>& run) {
  std::string input;
  char chunk[4096];
  for (;;) {
    std::size_t nl;
    while ((nl = input.find('\n')) == std::string::npos) {
      const ssize_t n = read(in_fd, chunk, sizeof(chunk));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        if (input.empty()) return 0;
        fmt::print(stderr, "worker: input ends inside a job line\n");
        return 2;
      }
      input.append(chunk, static_cast<std::size_t>(n));
    }
    const std::string line = input.substr(0, nl);
    input.erase(0, nl + 1);
    std::vector<std::string> fields = Split(line, '\t');
    if (fields.size() < 3 || fields[0].empty() || fields[1].empty()) {
      fmt::print(stderr, "worker: not a job line (OUT_FILE<tab>ERR_FILE<tab>ARG...): '{}'\n",
                 line.substr(0, 200));
      return 2;
    }
    const int out = open(fields[0].c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int err = open(fields[1].c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (out < 0 || err < 0) {
      fmt::print(stderr, "worker: cannot write the job's output {}: {}\n",
                 out < 0 ? fields[0] : fields[1], std::strerror(errno));
      return 2;
    }
    std::fflush(nullptr);
    const int saved_out = dup(1), saved_err = dup(2);
    dup2(out, 1);
    dup2(err, 2);
    close(out);
    close(err);
    int status = 1;
    try {
      status = run(std::vector<std::string>(fields.begin() + 2, fields.end()));
    } catch (const std::exception& e) {
      fmt::print(stderr, "worker: the job threw: {}\n", e.what());
    }
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    dup2(saved_out, 1);
    dup2(saved_err, 2);
    close(saved_out);
    close(saved_err);
    if (!WriteAll(control_fd, fmt::format("done {}\n", status))) return 0;  // the pool is gone
  }
}

}  // namespace slipstream
