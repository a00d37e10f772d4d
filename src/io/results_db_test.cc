#include "io/results_db.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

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

TEST(ResultsDb, AFileThatIsNotAResultsDatabaseIsAnInputError) {
  const std::string path = TempDb("slipstream_results_not_db.sqlite");
  std::ofstream(path) << "this is not sqlite, but it is long enough to look like a header......";
  EXPECT_THROW(ResultsDb db(path), InputError);
  EXPECT_THROW(ResultsDb db("/nonexistent-dir/x.sqlite"), InputError);
}

}  // namespace
}  // namespace slipstream
