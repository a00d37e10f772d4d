// `slipstream sweep`: every (scenario, strategy, parameter set) race, each a `slipstream race
// --json` child process (so races are isolated and a crash costs one row), J at a time, into a
// SQLite database that makes the sweep resumable and shareable; under `mpirun -np K` the races are
// split across the ranks and rank 0 writes every row. `slipstream sweep report` summarizes it.
#include <fcntl.h>
#include <fmt/format.h>
#include <mpi.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli/commands.h"
#include "cli/track_source.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "eval/sweep_summary.h"
#include "io/results_db.h"
#include "io/scenario_yaml.h"
#include "sim/scenario_generator.h"
#include "slipstream_version.h"

extern char** environ;

namespace slipstream::cli {
namespace {

// The race options a parameter set may change (`--set key=value` becomes `--key value`).
const std::set<std::string> kSettable = {"perception-latency",
                                         "pause-scans",
                                         "optimized-gate",
                                         "grip-scale",
                                         "speed-scale",
                                         "controller",
                                         "mpc-model",
                                         "mpc-solver",
                                         "mpc-weights",
                                         "lidar",
                                         "nudge",
                                         "nudge-clearance",
                                         "preset"};

std::atomic<bool> g_stop{false};
extern "C" void OnStopSignal(int signal_number) {
  g_stop.store(true);
  std::signal(signal_number, SIG_DFL);
}

struct SweepState {
  int generate = 0;
  unsigned long long seed = 1;
  std::string scenarios_dir;
  std::string strategies = "paper";
  std::vector<std::string> sets;
  int jobs = 0;
  std::string db;
  bool no_free_lap_cache = false;
  bool report_json = false;
};

struct ScenarioJob {
  std::string name, path, hash;
  std::optional<std::int64_t> seed;
};

struct Job {
  const ScenarioJob* scenario = nullptr;
  std::string strategy, params, params_hash, key;
  std::vector<std::string> args;  // after `race`
};

std::string Version() { return "slipstream " SLIPSTREAM_VERSION; }

std::string Hostname() {
  char name[256] = {};
  gethostname(name, sizeof(name) - 1);
  return name;
}

std::string SelfExe() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the slipstream executable (/proc/self/exe)");
  return path.string();
}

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

// "grip-scale=0.87,pause-scans=20" → sorted, validated "key=value" pairs.
std::vector<std::pair<std::string, std::string>> ParseSet(const std::string& set) {
  std::map<std::string, std::string> pairs;
  for (const std::string& item : SplitList(set)) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      throw InputError(fmt::format("--set '{}': '{}' is not key=value", set, item));
    }
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (!kSettable.count(key)) {
      std::string keys;
      for (const std::string& k : kSettable) keys += (keys.empty() ? "" : ", ") + k;
      throw InputError(fmt::format("--set '{}': unknown key '{}' (one of: {})", set, key, keys));
    }
    if (!pairs.emplace(key, value).second) {
      throw InputError(fmt::format("--set '{}': key '{}' given twice", set, key));
    }
  }
  return {pairs.begin(), pairs.end()};
}

std::vector<ScenarioJob> Scenarios(const SweepState& state, const std::string& temp_dir) {
  std::vector<ScenarioJob> out;
  if (state.generate > 0) {
    const Track track = LoadSelectedTrack({});
    for (int i = 0; i < state.generate; ++i) {
      const auto seed = static_cast<std::int64_t>(state.seed) + i;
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
  if (!std::filesystem::is_directory(state.scenarios_dir, ec)) {
    throw InputError(fmt::format("--scenarios {}: not a directory", state.scenarios_dir));
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(state.scenarios_dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    throw InputError(fmt::format("--scenarios {}: no .yaml scenario files", state.scenarios_dir));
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

std::vector<Job> Jobs(const SweepState& state, const std::vector<ScenarioJob>& scenarios) {
  std::vector<std::string> strategies = SplitList(state.strategies);
  for (const std::string& s : strategies) {
    if (s != "paper" && s != "lanes") {
      throw InputError(fmt::format("--strategy '{}': expected paper or lanes", s));
    }
  }
  std::vector<std::string> sets = state.sets.empty() ? std::vector<std::string>{""} : state.sets;
  std::vector<Job> jobs;
  for (const std::string& set : sets) {
    const auto pairs =
        set.empty() ? std::vector<std::pair<std::string, std::string>>{} : ParseSet(set);
    std::string params;
    std::vector<std::string> args;
    for (const auto& [k, v] : pairs) {
      params += (params.empty() ? "" : ",") + k + "=" + v;
      args.push_back("--" + k);
      args.push_back(v);
    }
    for (const std::string& strategy : strategies) {
      for (const ScenarioJob& scenario : scenarios) {
        Job job;
        job.scenario = &scenario;
        job.strategy = strategy;
        job.params = params;
        job.params_hash = StableHash(params);
        job.key = StableHash(scenario.hash + "|" + strategy + "|" + params + "|" + Version());
        job.args = {"race", "--scenario", scenario.path, "--strategy", strategy};
        job.args.insert(job.args.end(), args.begin(), args.end());
        // Races that share a track, start, car and stack share their free lap (race computes
        // the key): the generated scenarios differ in their NPCs only, so a sweep runs the free
        // lap once per strategy and set instead of once per race.
        if (!state.no_free_lap_cache) {
          job.args.insert(job.args.end(), {"--free-lap-cache", state.db + ".free-laps"});
        }
        job.args.push_back("--json");
        jobs.push_back(std::move(job));
      }
    }
  }
  return jobs;
}

// A `slipstream race` child with its stdout and stderr read through pipes.
struct Child {
  pid_t pid = -1;
  int out = -1, err = -1;
  std::string stdout_text, stderr_text;
  std::size_t job = 0;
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
  Child c;
  c.job = job;
  const int rc = posix_spawn(&c.pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  close(err[1]);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", exe, rc));
  c.out = out[0];
  c.err = err[0];
  return c;
}

RaceRow RowOf(const Job& job, const nlohmann::json& j, const std::string& runner) {
  RaceRow r;
  r.key = job.key;
  r.scenario = job.scenario->name;
  r.scenario_hash = job.scenario->hash;
  r.seed = job.scenario->seed;
  r.strategy = job.strategy;
  r.params = job.params;
  r.params_hash = job.params_hash;
  r.version = Version();
  r.has_finished = j.at("hasFinished").get<int>() != 0;
  r.time = j.at("time");
  r.raw_time = j.at("rawTime");
  r.contact_penalty = j.at("contactPenalty");
  r.track_limit_penalty = j.at("trackLimitPenalty");
  r.contacts = j.at("contacts");
  r.overtakes = j.at("overtakes");
  r.npcs = j.at("npcs");
  r.avg_speed = j.at("avgSpeed");
  r.peak_speed = j.at("peakSpeed");
  r.distance = j.at("distance");
  r.free_lap_time = j.at("freeLapTime");
  r.time_over_free_lap = j.at("timeOverFreeLap");
  r.wall_time = j.at("wallTime");
  r.host = runner;
  r.finished_at = UtcNow();
  return r;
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
  Progress(std::size_t total, bool enabled)
      : total_(total),
        enabled_(enabled),
        tty_(isatty(2) != 0),
        start_(std::chrono::steady_clock::now()) {}
  void Update(std::size_t done, std::size_t running) {
    if (!enabled_ || total_ == 0) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta =
        done > 0 ? elapsed / static_cast<double>(done) * static_cast<double>(total_ - done) : 0.0;
    const std::string eta_text = done > 0 ? Duration(eta) : "?";
    if (tty_) {
      const std::size_t width = 30, filled = width * done / total_;
      fmt::print(stderr, "\r[{}{}] {}/{} races, {} running here, ETA {}   ",
                 std::string(filled, '#'), std::string(width - filled, '.'), done, total_, running,
                 eta_text);
      if (done == total_) fmt::print(stderr, "\n");
    } else if (done * 10 / total_ != last_tenth_ || done == total_) {
      last_tenth_ = done * 10 / total_;
      fmt::print(stderr, "sweep: {}/{} races done, ETA {}\n", done, total_, eta_text);
    }
  }

 private:
  std::size_t total_;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_;
  std::size_t last_tenth_ = 0;
};

// Runs jobs[indices] `parallel` at a time; on_result(job, exit status, stdout, stderr) for each.
// Returns early (killing the children) when a stop is requested or on_result returns false.
template <typename OnResult, typename Poll>
void RunPool(const std::string& exe, const std::vector<Job>& jobs,
             const std::vector<std::size_t>& indices, int parallel, std::size_t& running_now,
             OnResult on_result, Poll poll_other) {
  std::vector<Child> running;
  std::size_t next = 0;
  bool stopping = false;
  while (next < indices.size() || !running.empty()) {
    if (g_stop.load()) stopping = true;
    while (!stopping && next < indices.size() && static_cast<int>(running.size()) < parallel) {
      const std::size_t job = indices[next++];
      running.push_back(Spawn(exe, jobs[job].args, job));
    }
    running_now = running.size();
    if (stopping) {
      for (Child& c : running) {
        kill(c.pid, SIGTERM);
        waitpid(c.pid, nullptr, 0);
        close(c.out);
        close(c.err);
      }
      return;
    }
    std::vector<pollfd> fds;
    for (const Child& c : running) {
      fds.push_back({c.out, static_cast<short>(c.out >= 0 ? POLLIN : 0), 0});
      fds.push_back({c.err, static_cast<short>(c.err >= 0 ? POLLIN : 0), 0});
    }
    poll(fds.data(), fds.size(), 50);
    poll_other();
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
          (k == 0 ? c.stdout_text : c.stderr_text).append(buf, static_cast<std::size_t>(n));
        } else {
          close(fd);
          fd = -1;
        }
      }
      if (c.out < 0 && c.err < 0) done.push_back(i);
    }
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      Child c = std::move(running[*it]);
      running.erase(running.begin() + static_cast<long>(*it));
      running_now = running.size();
      int status = 0;
      waitpid(c.pid, &status, 0);
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      if (!on_result(c.job, code, c.stdout_text, c.stderr_text)) stopping = true;
    }
  }
}

// Runs `args` to completion through the same pool (both pipes drained as they fill): exit status,
// stdout, stderr.
std::tuple<int, std::string, std::string> RunToEnd(const std::string& exe,
                                                   const std::vector<std::string>& args) {
  std::vector<Job> one(1);
  one[0].args = args;
  std::tuple<int, std::string, std::string> result{-1, "", ""};
  std::size_t running = 0;
  RunPool(
      exe, one, {0}, 1, running,
      [&](std::size_t, int code, const std::string& out, const std::string& err) {
        result = {code, out, err};
        return true;
      },
      [] {});
  return result;
}

}  // namespace

namespace {

// MPI message tags: a finished race (job index, exit code, stdout, stderr) and a rank's end.
constexpr int kTagResult = 1, kTagDone = 2;

struct Mpi {
  int rank = 0, size = 1;
  bool active = false;
};

// Under mpirun (OpenMPI sets OMPI_COMM_WORLD_SIZE) the sweep is split across the ranks.
Mpi StartMpi() {
  Mpi m;
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (size == nullptr || std::atoi(size) < 2) return m;
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &m.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &m.size);
  m.active = true;
  return m;
}

// Where a race ran: the host, and the MPI rank under mpirun.
std::string Runner(const Mpi& mpi) {
  return mpi.active ? fmt::format("{}/rank{}", Hostname(), mpi.rank) : Hostname();
}

void SendResult(const Mpi& mpi, std::size_t job, int code, const std::string& out,
                const std::string& err) {
  nlohmann::json j = {
      {"job", job}, {"code", code}, {"stdout", out}, {"stderr", err}, {"runner", Runner(mpi)}};
  const std::string text = j.dump();
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
}

int RunSweep(const SweepState& state) {
  if ((state.generate > 0) == !state.scenarios_dir.empty()) {
    throw InputError("sweep: give either --generate N (with --seed S) or --scenarios DIR");
  }
  if (state.generate < 0 || state.generate > 100000) {
    throw InputError("--generate: must be 1..100000 scenarios");
  }
  const int parallel =
      state.jobs > 0 ? state.jobs : std::max(1, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
  const Mpi mpi = StartMpi();
  const bool coordinator = mpi.rank == 0;
  const std::string exe = SelfExe();
  // Generated scenarios go to a directory of this process's own, removed at the end.
  const std::filesystem::path temp = std::filesystem::temp_directory_path() /
                                     fmt::format("slipstream-sweep-{}-{}", getpid(), mpi.rank);
  std::filesystem::create_directories(temp);
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } cleanup{temp};
  const std::vector<ScenarioJob> scenarios = Scenarios(state, temp.string());
  const std::vector<Job> jobs = Jobs(state, scenarios);

  std::unique_ptr<ResultsDb> db;
  std::vector<std::size_t> pending;  // indices into jobs, claimed by this sweep
  std::size_t finished_before = 0, claimed_elsewhere = 0;
  const std::string host = Hostname();
  // Under mpirun every rank waits for rank 0's list of pending races: an error on rank 0 must
  // reach them (as a count of ~0) rather than leave them waiting.
  std::string coordinator_error;
  if (coordinator) try {
      // Reject a bad parameter set before its first race (and before creating the database):
      // `race --check` with each.
      std::set<std::string> checked;
      for (const Job& job : jobs) {
        if (!checked.insert(job.strategy + "|" + job.params).second) continue;
        std::vector<std::string> args = job.args;
        args.push_back("--check");
        const auto [code, out, err] = RunToEnd(exe, args);
        if (code != 0) {
          std::string line = err.substr(0, err.find('\n'));
          if (line.rfind("slipstream: ", 0) == 0) line = line.substr(12);
          throw InputError(
              fmt::format("--set '{}' with --strategy {}: {}", job.params, job.strategy, line));
        }
      }
      db = std::make_unique<ResultsDb>(state.db);
      for (std::size_t i = 0; i < jobs.size(); ++i) {
        switch (db->Claim(jobs[i].key, host, getpid())) {
          case JobState::kFinished:
            ++finished_before;
            break;
          case JobState::kClaimedByOther:
            ++claimed_elsewhere;
            break;
          default:
            pending.push_back(i);
        }
      }
    } catch (const std::exception& e) {
      if (!mpi.active) throw;
      coordinator_error = e.what();
    }
  if (mpi.active) {
    constexpr unsigned long long kError = ~0ull;
    unsigned long long count = coordinator_error.empty() ? pending.size() : kError;
    MPI_Bcast(&count, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    if (count == kError) {
      MPI_Finalize();
      if (coordinator) throw InputError(coordinator_error);
      return 2;
    }
    pending.resize(count);
    std::vector<unsigned long long> wire(pending.begin(), pending.end());
    MPI_Bcast(wire.data(), static_cast<int>(count), MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    pending.assign(wire.begin(), wire.end());
  }
  // This rank's share: every size-th pending job.
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(mpi.rank); i < pending.size();
       i += static_cast<std::size_t>(mpi.size)) {
    mine.push_back(pending[i]);
  }

  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  Progress progress(pending.size(), coordinator);
  std::size_t done = 0, failed = 0, stored = 0, running_now = 0;
  int ranks_done = 1;
  std::set<std::size_t> unfinished(pending.begin(), pending.end());
  std::string first_failure;
  const auto t0 = std::chrono::steady_clock::now();
  // Rank 0: store a result (its own or a rank's).
  const auto store = [&](std::size_t job, int code, const std::string& out, const std::string& err,
                         const std::string& runner) {
    ++done;
    unfinished.erase(job);
    if (code == 0) {
      try {
        stored += db->Insert(RowOf(jobs[job], nlohmann::json::parse(out), runner)) ? 1 : 0;
      } catch (const nlohmann::json::exception& e) {
        ++failed;
        db->Release(jobs[job].key);
        if (first_failure.empty()) first_failure = fmt::format("unreadable output: {}", e.what());
      }
    } else {
      ++failed;
      db->Release(jobs[job].key);
      if (first_failure.empty()) {
        first_failure = fmt::format("{} ({}): exit {}: {}", jobs[job].scenario->name,
                                    jobs[job].strategy, code, err.substr(0, err.find('\n')));
      }
    }
    progress.Update(done, running_now);
  };
  const auto receive = [&] {
    if (!mpi.active || !coordinator) return;
    for (;;) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (!flag) return;
      int length = 0;
      MPI_Get_count(&status, MPI_CHAR, &length);
      std::string text(static_cast<std::size_t>(length), '\0');
      MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      if (status.MPI_TAG == kTagDone) {
        ++ranks_done;
        continue;
      }
      const nlohmann::json j = nlohmann::json::parse(text);
      store(j.at("job").get<std::size_t>(), j.at("code").get<int>(),
            j.at("stdout").get<std::string>(), j.at("stderr").get<std::string>(),
            j.at("runner").get<std::string>());
    }
  };
  progress.Update(0, 0);
  RunPool(
      exe, jobs, mine, parallel, running_now,
      [&](std::size_t job, int code, const std::string& out, const std::string& err) {
        if (coordinator) {
          store(job, code, out, err, Runner(mpi));
        } else {
          SendResult(mpi, job, code, out, err);
        }
        return true;
      },
      receive);
  if (mpi.active) {
    if (coordinator) {
      while (ranks_done < mpi.size) {
        receive();
        usleep(20000);
      }
    } else {
      char nothing = 0;
      MPI_Send(&nothing, 0, MPI_CHAR, 0, kTagDone, MPI_COMM_WORLD);
    }
    MPI_Finalize();
  }
  if (!coordinator) return 0;
  for (const std::size_t job : unfinished) db->Release(jobs[job].key);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print(
      "sweep: {} races in {} ({} scenarios x {} strategy/parameter sets); {} already done, {} "
      "claimed by another sweep, {} run now: {} stored, {} failed{}\n",
      jobs.size(), state.db, scenarios.size(),
      jobs.size() / std::max<std::size_t>(1, scenarios.size()), finished_before, claimed_elsewhere,
      done, stored, failed,
      mpi.active ? fmt::format(" ({} MPI ranks x --jobs {})", mpi.size, parallel)
                 : fmt::format(" (--jobs {})", parallel));
  if (done > 0) {
    fmt::print("sweep: wall {:.1f} s, {:.1f} races per minute\n", wall,
               60.0 * static_cast<double>(done) / wall);
  }
  if (!first_failure.empty()) fmt::print(stderr, "sweep: first failure: {}\n", first_failure);
  if (g_stop.load()) {
    fmt::print(stderr,
               "sweep: interrupted with {} races left; run the same command again to "
               "finish them\n",
               pending.size() - done);
    return 130;
  }
  return failed > 0 ? 1 : 0;
}

int RunReport(const SweepState& state) {
  if (!std::filesystem::exists(state.db)) {
    throw InputError(fmt::format("--db {}: no such file", state.db));
  }
  ResultsDb db(state.db);
  const std::vector<RaceRow> rows = db.Rows();
  if (rows.empty()) throw InputError(fmt::format("--db {}: no races stored yet", state.db));
  const std::vector<SetSummary> sets = SummarizeSets(rows);
  const std::vector<SetComparison> comparisons = CompareSets(rows);
  std::set<std::string> versions;
  for (const RaceRow& r : rows) versions.insert(r.version);
  if (state.report_json) {
    nlohmann::ordered_json j;
    j["db"] = state.db;
    j["races"] = rows.size();
    j["versions"] = versions;
    j["sets"] = nlohmann::ordered_json::array();
    for (const SetSummary& s : sets) {
      j["sets"].push_back(
          {{"strategy", s.strategy},
           {"params", s.params},
           {"races", s.races},
           {"finishRate", s.finish_rate},
           {"contactRate", s.contact_rate},
           {"meanContacts", s.mean_contacts},
           {"meanOvertakes", s.mean_overtakes},
           {"timeOverFreeLap", {{"p50", s.p50}, {"p90", s.p90}, {"worst", s.worst}}}});
    }
    j["comparisons"] = nlohmann::ordered_json::array();
    for (const SetComparison& c : comparisons) {
      j["comparisons"].push_back({{"strategy", c.strategy},
                                  {"params", c.params},
                                  {"baselineStrategy", sets[0].strategy},
                                  {"baselineParams", sets[0].params},
                                  {"pairedScenarios", c.paired},
                                  {"meanDeltaTimeOverFreeLap", c.mean_delta},
                                  {"faster", c.faster},
                                  {"slower", c.slower},
                                  {"meanDeltaContacts", c.contact_delta}});
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  auto name = [](const std::string& strategy, const std::string& params) {
    return params.empty() ? strategy : strategy + " " + params;
  };
  fmt::print("{}: {} races ({})\n\n", state.db, rows.size(),
             fmt::format("{}", fmt::join(versions, ", ")));
  fmt::print(
      "| set | races | finished | with contact | contacts/race | overtakes/race | "
      "time/free p50 | p90 | worst |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const SetSummary& s : sets) {
    fmt::print("| {} | {} | {:.0f} % | {:.0f} % | {:.2f} | {:.2f} | {:.4f} | {:.4f} | {:.4f} |\n",
               name(s.strategy, s.params), s.races, 100.0 * s.finish_rate, 100.0 * s.contact_rate,
               s.mean_contacts, s.mean_overtakes, s.p50, s.p90, s.worst);
  }
  if (!comparisons.empty()) {
    fmt::print("\nagainst {} (same scenarios, both finished):\n",
               name(sets[0].strategy, sets[0].params));
    for (const SetComparison& c : comparisons) {
      fmt::print(
          "  {}: {} scenarios, time/free lap {:+.4f} on average, faster on {}, slower on "
          "{}; contacts/race {:+.2f}\n",
          name(c.strategy, c.params), c.paired, c.mean_delta, c.faster, c.slower, c.contact_delta);
    }
  }
  return 0;
}

}  // namespace

Command AddSweepCommand(CLI::App& app) {
  auto state = std::make_shared<SweepState>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Race every (scenario, strategy, parameter set) into a SQLite database, J races at a time; "
      "resumable (rerun the same command after a kill), several sweeps may share one database, "
      "and under `mpirun -np K` the races are split across the ranks. `sweep report` summarizes");
  cmd->add_option("--generate", state->generate,
                  "race N generated scenarios (`scenario generate`), seeds S .. S+N-1");
  cmd->add_option("--seed", state->seed, "first seed of --generate (default 1)");
  cmd->add_option("--scenarios", state->scenarios_dir,
                  "race every .yaml scenario file in this directory instead");
  cmd->add_option("--strategy", state->strategies,
                  "comma-separated strategies (paper, lanes; default paper)");
  cmd->add_option("--set", state->sets,
                  "a parameter set: comma-separated key=value race options (perception-latency, "
                  "pause-scans, optimized-gate, grip-scale, speed-scale, controller, mpc-solver, "
                  "mpc-weights, mpc-model, lidar, nudge, nudge-clearance, preset), e.g. --set "
                  "grip-scale=0.87,pause-scans=20; repeat for "
                  "several sets; none: the defaults");
  cmd->add_option("--jobs", state->jobs, "races at once (default: the number of cores)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--db", state->db, "the SQLite results database (created)");
  cmd->add_flag("--no-free-lap-cache", state->no_free_lap_cache,
                "run every race's free lap (by default races sharing a track, start, car and "
                "stack share one, kept in DB.free-laps/)");
  CLI::App* report = cmd->add_subcommand(
      "report",
      "Per strategy/parameter set: finish and contact rates, contacts, time / free "
      "lap percentiles; and each set against the baseline (the default parameters, "
      "paper strategy) on the same scenarios");
  report->add_option("--db", state->db, "the results database")->required();
  report->add_flag("--json", state->report_json, "print JSON");
  return {cmd, [state, report]() {
            if (report->parsed()) return RunReport(*state);
            if (state->db.empty()) throw InputError("sweep: --db FILE is required");
            return RunSweep(*state);
          }};
}

}  // namespace slipstream::cli
