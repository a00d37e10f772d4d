#include "race/process_pool.h"

#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <stdexcept>

extern char** environ;

namespace slipstream {
namespace {

using Clock = std::chrono::steady_clock;

// A child with its stdout and stderr read through pipes.
struct Child {
  pid_t pid = -1;
  int out = -1, err = -1;
  ProcessResult result;
  std::size_t job = 0;
  Clock::time_point start = Clock::now();
};

Child Spawn(const std::string& exe, const std::vector<std::string>& args, std::size_t job) {
  int out[2], err[2];
  if (pipe(out) != 0 || pipe(err) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  posix_spawn_file_actions_addclose(&actions, err[0]);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // Its own process group, so that a kill reaches whatever it started too (a wrapper script's
  // race), and the pipes close.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  Child c;
  c.job = job;
  const int rc = posix_spawn(&c.pid, exe.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  close(err[1]);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", exe, rc));
  c.out = out[0];
  c.err = err[0];
  return c;
}

}  // namespace

void RunProcesses(const std::string& exe, const std::vector<std::vector<std::string>>& args,
                  const std::vector<std::size_t>& jobs, const ProcessPoolOptions& options,
                  const ProcessPoolHooks& hooks) {
  const int parallel = std::max(1, options.parallel);
  std::vector<Child> running;
  std::size_t next = 0;
  bool stopping = false;
  const auto report_running = [&] {
    if (hooks.on_running) hooks.on_running(running.size());
  };
  while (next < jobs.size() || !running.empty()) {
    if (hooks.stop && hooks.stop()) stopping = true;
    while (!stopping && next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const std::size_t job = jobs[next++];
      running.push_back(Spawn(exe, args[job], job));
    }
    report_running();
    if (stopping) {
      for (Child& c : running) {
        kill(-c.pid, SIGTERM);
        waitpid(c.pid, nullptr, 0);
        if (c.out >= 0) close(c.out);
        if (c.err >= 0) close(c.err);
      }
      return;
    }
    std::vector<pollfd> fds;
    for (const Child& c : running) {
      fds.push_back({c.out, static_cast<short>(c.out >= 0 ? POLLIN : 0), 0});
      fds.push_back({c.err, static_cast<short>(c.err >= 0 ? POLLIN : 0), 0});
    }
    poll(fds.data(), fds.size(), 50);
    if (hooks.poll) hooks.poll();
    char buf[65536];
    std::vector<std::size_t> done;
    for (std::size_t i = 0; i < running.size(); ++i) {
      Child& c = running[i];
      for (int k = 0; k < 2; ++k) {
        int& fd = k == 0 ? c.out : c.err;
        if (fd < 0 ||
            (fds[2 * i + static_cast<std::size_t>(k)].revents & (POLLIN | POLLHUP)) == 0) {
          continue;
        }
        const ssize_t n = read(fd, buf, sizeof(buf));
        if (n > 0) {
          std::string& kept = k == 0 ? c.result.out : c.result.err;
          kept.append(buf,
                      std::min(static_cast<std::size_t>(n),
                               kProcessOutputKept - std::min(kProcessOutputKept, kept.size())));
        } else {
          close(fd);
          fd = -1;
        }
      }
      if (c.out < 0 && c.err < 0) {
        done.push_back(i);
      } else if (options.timeout > 0.0 && !c.result.timed_out &&
                 std::chrono::duration<double>(Clock::now() - c.start).count() > options.timeout) {
        // Its pipes close when it dies; it is collected above on a later turn.
        kill(-c.pid, SIGKILL);
        c.result.timed_out = true;
      }
    }
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      Child c = std::move(running[*it]);
      running.erase(running.begin() + static_cast<long>(*it));
      report_running();
      int status = 0;
      waitpid(c.pid, &status, 0);
      c.result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      c.result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      c.result.wall = std::chrono::duration<double>(Clock::now() - c.start).count();
      if (hooks.on_result && !hooks.on_result(c.job, c.result)) stopping = true;
    }
  }
}

ProcessResult RunProcess(const std::string& exe, const std::vector<std::string>& args,
                         double timeout) {
  ProcessResult result;
  ProcessPoolHooks hooks;
  hooks.on_result = [&](std::size_t, const ProcessResult& r) {
    result = r;
    return true;
  };
  RunProcesses(exe, {args}, {0}, {.parallel = 1, .timeout = timeout}, hooks);
  return result;
}

std::string HostName() {
  char name[256] = {};
  gethostname(name, sizeof(name) - 1);
  return name;
}

std::string SelfExecutable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the slipstream executable (/proc/self/exe)");
  return path.string();
}

}  // namespace slipstream
