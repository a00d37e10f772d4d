#include "race/worker_pool.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace slipstream {
namespace {

// A worker in the shell that speaks the protocol: each job's first argument says what to do.
constexpr const char* kFakeWorker = R"(#!/bin/bash
while IFS=$'\t' read -r -a f; do
  out=${f[0]}; err=${f[1]}
  case "${f[2]}" in
    echo) echo "${f[3]}" > "$out"; echo "e${f[3]}" > "$err"; echo "done ${f[4]:-0}";;
    pid) echo $$ > "$out"; : > "$err"; echo "done 0";;
    crash) : > "$out"; echo dying > "$err"; kill -SEGV $$;;
    hang) : > "$out"; echo started > "$err"; sleep 30; echo "done 0";;
    garbage) echo hello;;
  esac
done
)";

WorkerPoolOptions Options(int parallel, int jobs_per_worker, double timeout = 0.0) {
  WorkerPoolOptions o;
  o.parallel = parallel;
  o.jobs_per_worker = jobs_per_worker;
  o.timeout = timeout;
  return o;
}

class WorkerPoolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("worker_pool_test_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    worker_ = (dir_ / "worker.sh").string();
    std::ofstream(worker_) << kFakeWorker;
    std::filesystem::permissions(worker_, std::filesystem::perms::owner_all);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::vector<ProcessResult> Run(const std::vector<std::vector<std::string>>& args,
                                 WorkerPoolOptions options, std::size_t* most = nullptr) {
    options.scratch_dir = dir_.string();
    std::vector<ProcessResult> results(args.size());
    std::vector<std::size_t> jobs;
    for (std::size_t i = 0; i < args.size(); ++i) jobs.push_back(i);
    ProcessPoolHooks hooks;
    hooks.on_result = [&](std::size_t job, const ProcessResult& r) {
      results[job] = r;
      return true;
    };
    hooks.on_running = [&](std::size_t n) {
      if (most) *most = std::max(*most, n);
    };
    RunWorkers(worker_, {}, args, jobs, options, hooks);
    return results;
  }

  std::filesystem::path dir_;
  std::string worker_;
};

TEST_F(WorkerPoolTest, RunsEveryJobWithItsStatusAndBothStreams) {
  std::vector<std::vector<std::string>> args;
  for (int i = 0; i < 5; ++i) args.push_back({"echo", std::to_string(i), std::to_string(i + 2)});
  std::size_t most = 0;
  const std::vector<ProcessResult> r = Run(args, Options(2, 2), &most);
  for (int i = 0; i < 5; ++i) {
    const ProcessResult& ri = r[static_cast<std::size_t>(i)];
    EXPECT_EQ(ri.status, i + 2);
    EXPECT_EQ(ri.signal, 0);
    EXPECT_FALSE(ri.timed_out);
    EXPECT_EQ(ri.out, std::to_string(i) + "\n");
    EXPECT_EQ(ri.err, "e" + std::to_string(i) + "\n");
  }
  EXPECT_LE(most, 2u);
  EXPECT_GE(most, 1u);
}

TEST_F(WorkerPoolTest, AWorkerServesItsJobsThenIsReplaced) {
  const std::vector<std::vector<std::string>> args(7, {"pid"});
  const std::vector<ProcessResult> r = Run(args, Options(1, 3));
  std::set<std::string> pids;
  for (const ProcessResult& ri : r) {
    EXPECT_EQ(ri.status, 0);
    pids.insert(ri.out);
  }
  EXPECT_EQ(pids.size(), 3u);  // 3 + 3 + 1 jobs
}

TEST_F(WorkerPoolTest, ACrashIsThatJobsResultAndTheOthersGoOn) {
  const std::vector<ProcessResult> r =
      Run({{"echo", "a"}, {"crash"}, {"echo", "b"}, {"echo", "c"}}, Options(1, 10));
  EXPECT_EQ(r[1].signal, 11);
  EXPECT_EQ(r[1].status, 128 + 11);
  EXPECT_EQ(r[1].err, "dying\n");
  EXPECT_EQ(r[0].out, "a\n");
  EXPECT_EQ(r[2].out, "b\n");
  EXPECT_EQ(r[3].out, "c\n");
  EXPECT_EQ(r[3].status, 0);
}

TEST_F(WorkerPoolTest, AJobPastTheTimeoutIsKilledWithWhatItStartedAndTheNextRuns) {
  const std::vector<ProcessResult> r = Run({{"hang"}, {"echo", "next"}}, Options(1, 10, 0.5));
  EXPECT_TRUE(r[0].timed_out);
  EXPECT_EQ(r[0].signal, 9);
  EXPECT_EQ(r[0].err, "started\n");
  EXPECT_LT(r[0].wall, 10.0);  // not the 30 s of the sleep it started: its group was killed
  EXPECT_FALSE(r[1].timed_out);
  EXPECT_EQ(r[1].out, "next\n");
}

TEST_F(WorkerPoolTest, AnAnswerOutsideTheProtocolFailsTheJobAndReplacesTheWorker) {
  const std::vector<ProcessResult> r = Run({{"garbage"}, {"echo", "after"}}, Options(1, 10));
  EXPECT_EQ(r[0].status, 1);
  EXPECT_NE(r[0].err.find("unexpected line 'hello'"), std::string::npos) << r[0].err;
  EXPECT_EQ(r[1].out, "after\n");
}

TEST_F(WorkerPoolTest, RefusesAnArgumentWithATab) {
  EXPECT_THROW(Run({{"echo", "a\tb"}}, {}), std::invalid_argument);
}

// The worker's side, in this process: the job's prints land in its files (C and C++ streams
// both), the answers on the control pipe.
TEST_F(WorkerPoolTest, ServeWorkerJobsRedirectsEachJobAndAnswersWithItsStatus) {
  int in[2], control[2];
  ASSERT_EQ(pipe(in), 0);
  ASSERT_EQ(pipe(control), 0);
  const std::string out1 = (dir_ / "1.out").string(), err1 = (dir_ / "1.err").string();
  const std::string out2 = (dir_ / "2.out").string(), err2 = (dir_ / "2.err").string();
  const std::string lines =
      out1 + "\t" + err1 + "\tfirst\t3\n" + out2 + "\t" + err2 + "\tsecond\t0\n";
  ASSERT_EQ(write(in[1], lines.data(), lines.size()), static_cast<ssize_t>(lines.size()));
  close(in[1]);
  std::vector<std::vector<std::string>> seen;
  const int rc = ServeWorkerJobs(in[0], control[1], [&](const std::vector<std::string>& args) {
    seen.push_back(args);
    std::printf("c-%s ", args[0].c_str());
    std::cout << "cpp-" << args[0];
    std::cerr << "warn-" << args[0];
    return std::stoi(args[1]);
  });
  close(in[0]);
  close(control[1]);
  EXPECT_EQ(rc, 0);
  char buf[256] = {};
  const ssize_t n = read(control[0], buf, sizeof(buf) - 1);
  close(control[0]);
  EXPECT_EQ(std::string(buf, static_cast<std::size_t>(std::max<ssize_t>(0, n))),
            "done 3\ndone 0\n");
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[1], (std::vector<std::string>{"second", "0"}));
  const auto text = [](const std::string& path) {
    std::ifstream f(path);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  EXPECT_EQ(text(out1), "c-first cpp-first");
  EXPECT_EQ(text(err1), "warn-first");
  EXPECT_EQ(text(out2), "c-second cpp-second");
}

TEST_F(WorkerPoolTest, ServeWorkerJobsRefusesALineThatIsNotAJob) {
  int in[2], control[2];
  ASSERT_EQ(pipe(in), 0);
  ASSERT_EQ(pipe(control), 0);
  const std::string line = "just words\n";
  ASSERT_EQ(write(in[1], line.data(), line.size()), static_cast<ssize_t>(line.size()));
  close(in[1]);
  int calls = 0;
  testing::internal::CaptureStderr();
  const int rc = ServeWorkerJobs(in[0], control[1], [&](const std::vector<std::string>&) {
    ++calls;
    return 0;
  });
  const std::string said = testing::internal::GetCapturedStderr();
  close(in[0]);
  close(control[1]);
  close(control[0]);
  EXPECT_EQ(rc, 2);
  EXPECT_EQ(calls, 0);
  EXPECT_NE(said.find("not a job line"), std::string::npos) << said;
}

}  // namespace
}  // namespace slipstream
