#include "race/race_cache.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "common/input_error.h"

namespace slipstream {
namespace {

std::filesystem::path FreshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("race_cache_test_" + name + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(RaceCacheTest, FreeLapRoundTrips) {
  const RaceCache cache(FreshDir("round"));
  EXPECT_FALSE(cache.ReadFreeLap("abc").has_value());
  cache.WriteFreeLap("abc", {101.25, true, 103.5});
  const std::optional<FreeLapEntry> entry = cache.ReadFreeLap("abc");
  ASSERT_TRUE(entry.has_value());
  EXPECT_EQ(entry->time, 101.25);
  EXPECT_TRUE(entry->finished);
  EXPECT_EQ(entry->sim_time, 103.5);
  std::filesystem::remove_all(cache.dir());
}

TEST(RaceCacheTest, LinesRoundTripEveryPointField) {
  const RaceCache cache(FreshDir("lines"));
  RaceLines lines;
  lines.raceline_solve_time = 0.25;
  for (std::size_t i = 0; i < lines.paths.size(); ++i) {
    LanePath& path = lines.paths[i];
    path.name = "path" + std::to_string(i);
    path.spacing = 1.0;
    path.lap_time = 90.0 + static_cast<double>(i);
    for (int k = 0; k < 3; ++k) {
      const double v = static_cast<double>(k) + 0.1 * static_cast<double>(i);
      path.points.push_back({v, v + 1, v + 2, v + 3, v + 4, v + 5, -0.16 + 0.01 * v});
      path.track_s.push_back(v);
      path.track_d.push_back(-v);
    }
  }
  lines.layout.offsets = {-4.0, 0.0, 4.0};
  lines.layout.spacing = 2.0;
  lines.layout.samples[0] = {{1.0, 2.0}, {3.0, 4.0}};
  cache.WriteLines("k", lines);
  const std::optional<RaceLines> read = cache.ReadLines("k");
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->raceline_solve_time, 0.25);
  for (std::size_t i = 0; i < lines.paths.size(); ++i) {
    const LanePath& a = lines.paths[i];
    const LanePath& b = read->paths[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.lap_time, b.lap_time);
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t k = 0; k < a.points.size(); ++k) {
      const msgs::TrajectoryPoint& p = a.points[k];
      const msgs::TrajectoryPoint& q = b.points[k];
      EXPECT_EQ(p.x, q.x);
      EXPECT_EQ(p.y, q.y);
      EXPECT_EQ(p.yaw, q.yaw);
      EXPECT_EQ(p.curvature, q.curvature);
      EXPECT_EQ(p.speed, q.speed);
      EXPECT_EQ(p.acceleration, q.acceleration);
      EXPECT_EQ(p.banking, q.banking) << "path " << i << " point " << k;
    }
    EXPECT_EQ(a.track_s, b.track_s);
    EXPECT_EQ(a.track_d, b.track_d);
  }
  EXPECT_EQ(read->layout.offsets, lines.layout.offsets);
  EXPECT_EQ(read->layout.samples[0].size(), 2u);
  std::filesystem::remove_all(cache.dir());
}

// flock(2) locks belong to an open file description, so two claims in one process exclude each
// other as two processes' do.
TEST(RaceCacheTest, AClaimExcludesASecondUntilReleased) {
  const RaceCache cache(FreshDir("claim"));
  {
    std::optional<RaceCache::Claim> first = cache.TryClaimFreeLap("k1");
    ASSERT_TRUE(first.has_value());
    EXPECT_FALSE(cache.TryClaimFreeLap("k1").has_value());
    EXPECT_TRUE(cache.TryClaimFreeLap("k2").has_value()) << "another key is another claim";
  }
  EXPECT_TRUE(cache.TryClaimFreeLap("k1").has_value()) << "released when the claim ends";
  std::filesystem::remove_all(cache.dir());
}

// The waiting race gets the claim when the runner of the free lap is done, and reads its entry.
TEST(RaceCacheTest, AWaiterGetsTheClaimWhenTheHolderExits) {
  const RaceCache cache(FreshDir("wait"));
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::optional<RaceCache::Claim> claim = cache.TryClaimFreeLap("lap");
    const char byte = claim ? 'y' : 'n';
    if (::write(ready[1], &byte, 1) != 1) ::_exit(2);
    ::usleep(200 * 1000);
    cache.WriteFreeLap("lap", {99.5, true, 100.0});
    ::_exit(0);  // the claim ends with the process
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ASSERT_EQ(byte, 'y');
  EXPECT_FALSE(cache.TryClaimFreeLap("lap").has_value());
  const RaceCache::Claim claim = cache.WaitForFreeLap("lap");
  const std::optional<FreeLapEntry> entry = cache.ReadFreeLap("lap");
  ASSERT_TRUE(entry.has_value()) << "the holder wrote its lap before it let go";
  EXPECT_EQ(entry->time, 99.5);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  ::close(ready[0]);
  ::close(ready[1]);
  std::filesystem::remove_all(cache.dir());
}

TEST(RaceCacheTest, AClaimInADirectoryThatIsGoneIsAnErrorNamingTheLock) {
  const RaceCache cache(FreshDir("gone"));
  std::filesystem::remove_all(cache.dir());
  try {
    cache.TryClaimFreeLap("x");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("free-lap-x.lock: cannot open the lock"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace slipstream
