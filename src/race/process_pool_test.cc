#include "race/process_pool.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace slipstream {
namespace {

ProcessResult Shell(const std::string& script, double timeout = 0.0) {
  return RunProcess("/bin/sh", {"-c", script}, timeout);
}

TEST(ProcessPool, KeepsTheExitStatusAndBothStreams) {
  const ProcessResult r = Shell("echo out; echo err >&2; exit 3");
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.signal, 0);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
  EXPECT_GE(r.wall, 0.0);
}

TEST(ProcessPool, ASignalIsReportedAsSuch) {
  const ProcessResult r = Shell("kill -SEGV $$");
  EXPECT_EQ(r.signal, 11);
  EXPECT_EQ(r.status, 128 + 11);
}

TEST(ProcessPool, AChildPastTheTimeoutIsKilledWithWhatItStarted) {
  // The subshell holds the pipes too: were only the shell killed, it would live on and say "late"
  // after 2 s; killing the child's process group ends both at once.
  const ProcessResult r = Shell("echo started >&2; (sleep 2; echo late >&2); echo never", 0.5);
  EXPECT_TRUE(r.timed_out);
  EXPECT_EQ(r.signal, 9);
  EXPECT_EQ(r.err, "started\n");
  EXPECT_EQ(r.out, "");
}

TEST(ProcessPool, OutputBeyondTheLimitIsDrainedNotKept) {
  // 40 MiB on stdout: the child finishes (its pipe never fills), 16 MiB are kept.
  const ProcessResult r = Shell("head -c 41943040 /dev/zero");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.size(), 16u << 20);
}

TEST(ProcessPool, RunsEveryJobAtMostParallelAtOnce) {
  std::vector<std::vector<std::string>> args;
  for (int i = 0; i < 5; ++i) args.push_back({"-c", "echo " + std::to_string(i)});
  std::vector<std::string> outs(5);
  std::size_t most = 0;
  ProcessPoolHooks hooks;
  hooks.on_result = [&](std::size_t job, const ProcessResult& r) {
    outs[job] = r.out;
    return true;
  };
  hooks.on_running = [&](std::size_t n) { most = std::max(most, n); };
  RunProcesses("/bin/sh", args, {0, 1, 2, 3, 4}, {.parallel = 2}, hooks);
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(outs[static_cast<std::size_t>(i)], std::to_string(i) + "\n");
  EXPECT_LE(most, 2u);
}

}  // namespace
}  // namespace slipstream
