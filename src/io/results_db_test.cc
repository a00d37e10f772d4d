#include "io/results_db.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <vector>

#include "common/input_error.h"

namespace slipstream {
namespace {

std::string TempDb(const std::string& name) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::path file = path;
    file += suffix;
    std::filesystem::remove(file);
  }
  return path.string();
}

RaceRow Row(const std::string& key) {
  RaceRow r;
  r.key = key;
  r.scenario = "scenario-a";
  r.scenario_hash = "hash-of-scenario-a";
  r.seed = 7;
  r.strategy = "paper";
  r.version = "test";
  r.has_finished = true;
  r.time = 101.5;
  r.contacts = 2;
  r.time_over_free_lap = 1.01;
  return r;
}

TEST(ResultsDb, RowsRoundTripAndAKeyIsStoredOnce) {
  const std::string path = TempDb("slipstream_results_roundtrip.sqlite");
  ResultsDb db(path);
  EXPECT_TRUE(db.Insert(Row("k1")));
  EXPECT_FALSE(db.Insert(Row("k1")));
  RaceRow other = Row("k2");
  other.seed.reset();
  EXPECT_TRUE(db.Insert(other));
  const std::vector<RaceRow> rows = db.Rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].time, 101.5);
  EXPECT_EQ(rows[0].contacts, 2);
  EXPECT_EQ(rows[0].seed.value_or(-1), 7);
  EXPECT_FALSE(rows[1].seed.has_value());
  EXPECT_TRUE(db.IntegrityOk());
}

TEST(ResultsDb, ClaimsExcludeOtherLiveSweepsAndExpireWithTheirProcess) {
  const std::string path = TempDb("slipstream_results_claims.sqlite");
  ResultsDb a(path), b(path);
  const std::int64_t me = getpid();
  EXPECT_EQ(a.Claim("k", "host", me), JobState::kClaimedByUs);
  EXPECT_EQ(a.Claim("k", "host", me), JobState::kClaimedByUs);  // ours already
  // Another live process on this host (our parent) holds it: not ours.
  EXPECT_EQ(b.Claim("k2", "host", getppid()), JobState::kClaimedByUs);
  EXPECT_EQ(a.Claim("k2", "host", me), JobState::kClaimedByOther);
  // A claim by a process that no longer exists is taken over.
  const pid_t child = fork();
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_EQ(b.Claim("k3", "host", child), JobState::kClaimedByUs);
  EXPECT_EQ(a.Claim("k3", "host", me), JobState::kClaimedByUs);
  // Another host's claim expires after stale_after seconds.
  EXPECT_EQ(b.Claim("k4", "elsewhere", 1), JobState::kClaimedByUs);
  EXPECT_EQ(a.Claim("k4", "host", me, 3600.0), JobState::kClaimedByOther);
  EXPECT_EQ(a.Claim("k4", "host", me, 0.0), JobState::kClaimedByUs);
  // A finished job cannot be claimed; inserting dropped the claim.
  EXPECT_TRUE(a.Insert(Row("k")));
  EXPECT_EQ(b.Claim("k", "host", getppid()), JobState::kFinished);
}

TEST(ResultsDb, AnErrorRowIsSkippedUntilRetriedAndAResultReplacesIt) {
  const std::string path = TempDb("slipstream_results_db_errors.db");
  ResultsDb db(path);
  ASSERT_EQ(db.Claim("k1", "host", 10), JobState::kClaimedByUs);
  RaceError e;
  e.key = "k1";
  e.scenario = "scenario-a";
  e.scenario_hash = "hash-of-scenario-a";
  e.strategy = "paper";
  e.version = "test";
  e.exit_status = 139;
  e.signal = 11;
  e.message = "Segmentation fault";
  db.InsertError(e);
  // The claim went with the error row: another sweep skips the race, a retry takes it.
  EXPECT_EQ(db.Claim("k1", "other-host", 20), JobState::kFailed);
  EXPECT_EQ(db.Claim("k1", "other-host", 20, 6 * 3600.0, /*retry_errors=*/true),
            JobState::kClaimedByUs);
  // A second failure replaces the first.
  e.exit_status = 137;
  e.signal = 9;
  e.timed_out = true;
  e.message = "killed after the 600 s race timeout";
  db.InsertError(e);
  std::vector<RaceError> errors = db.Errors();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].exit_status, 137);
  EXPECT_EQ(errors[0].signal, 9);
  EXPECT_TRUE(errors[0].timed_out);
  EXPECT_EQ(errors[0].message, "killed after the 600 s race timeout");
  EXPECT_FALSE(errors[0].seed.has_value());
  // A result of the same race (a retry that worked) removes the error row.
  EXPECT_TRUE(db.Insert(Row("k1")));
  EXPECT_TRUE(db.Errors().empty());
  EXPECT_EQ(db.Claim("k1", "host", 10), JobState::kFinished);
}

// Sweeps started together on one new file (tests/sweep_test.sh, a fleet under mpirun): every one
// opens it. SQLite answers a lock it cannot wait for without risking a deadlock (a read turning
// into a write while another connection writes: setting WAL, creating the tables) at once with
// SQLITE_BUSY, past the busy handler.
TEST(ResultsDb, ProcessesOpeningANewDatabaseAtOnceAllOpenIt) {
  constexpr int kRounds = 60, kProcesses = 4;
  int failures = 0;
  for (int round = 0; round < kRounds; ++round) {
    const std::string path = TempDb("slipstream_results_open_race.sqlite");
    const auto start = std::chrono::steady_clock::now() + std::chrono::milliseconds(20);
    std::vector<pid_t> children;
    for (int k = 0; k < kProcesses; ++k) {
      const pid_t pid = fork();
      ASSERT_GE(pid, 0);
      if (pid == 0) {
        while (std::chrono::steady_clock::now() < start) {
        }
        try {
          ResultsDb db(path);
          _exit(0);
        } catch (const std::exception&) {
          _exit(1);
        }
      }
      children.push_back(pid);
    }
    for (const pid_t pid : children) {
      int status = 0;
      waitpid(pid, &status, 0);
      failures += WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : 1;
    }
  }
  EXPECT_EQ(failures, 0) << "of " << kRounds * kProcesses << " opens";
}

TEST(ResultsDb, AFileThatIsNotAResultsDatabaseIsAnInputError) {
  const std::string path = TempDb("slipstream_results_not_db.sqlite");
  std::ofstream(path) << "this is not sqlite, but it is long enough to look like a header......";
  EXPECT_THROW(ResultsDb db(path), InputError);
  EXPECT_THROW(ResultsDb db("/nonexistent-dir/x.sqlite"), InputError);
}

}  // namespace
}  // namespace slipstream
