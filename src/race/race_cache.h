#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "io/scenario_yaml.h"
#include "planning/race_lines.h"
#include "race/race_config.h"

namespace slipstream {

/// A free lap as the cache keeps it.
struct FreeLapEntry {
  double time = 0.0;  ///< s, the score's time
  bool finished = false;
  double sim_time = 0.0;
};

/// What a race shares with other races and the keys it is stored under (hex hashes of content):
/// - the free lap depends on the track, the ego's start, the car, the simulation settings, the
///   config (less its name and logging) and this build, not on the NPCs; the seed only where it
///   draws noise (odometry, LiDAR range noise and dropout);
/// - the planner's lines (the raceline search and four speed profiles) on the track, the car, the
///   lines' parameters and this build.
/// Files the scenario names (map, track, vehicle) count by their content; built-in data is part of
/// the build, which counts by its version, executable size and modification time.
struct RaceCacheKeys {
  std::string free_lap;
  std::string lines;
};

/// `scenario` is the name or path the scenario was loaded from (its relative references are
/// resolved beside it).
RaceCacheKeys CacheKeysOf(const LoadedScenario& loaded, const std::string& scenario,
                          const RaceConfig& config);

/// A directory of free laps (`free-lap-KEY.json`) and lines (`lines-KEY.bin`) that races share:
/// `race --cache DIR`, and a sweep's `DB.cache/`. Entries are written to a temporary file and
/// renamed, so parallel races may write the same entry and a reader never sees half of one. An
/// entry that is not one is an error naming the file (delete it), not a silent re-run.
class RaceCache {
 public:
  /// A held claim on computing one entry: an exclusive flock(2) on `free-lap-KEY.lock`, released
  /// when this is destroyed or its process ends (a crashed or killed race frees it). The lock files
  /// stay in the directory (removing one a waiter has open would let two races hold "the" lock).
  class Claim {
   public:
    explicit Claim(int fd) : fd_(fd) {}
    Claim(Claim&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
    Claim& operator=(Claim&& other) noexcept {
      std::swap(fd_, other.fd_);
      return *this;
    }
    Claim(const Claim&) = delete;
    ~Claim();

   private:
    int fd_;
  };

  /// Creates the directory; throws InputError when it cannot.
  explicit RaceCache(std::filesystem::path dir);

  std::optional<FreeLapEntry> ReadFreeLap(const std::string& key) const;
  void WriteFreeLap(const std::string& key, const FreeLapEntry& entry) const;
  /// The claim on running the free lap of `key`, or nullopt while another race holds it (it is
  /// running that lap: race first, then WaitForFreeLap and read it).
  std::optional<Claim> TryClaimFreeLap(const std::string& key) const;
  /// Blocks until no other race holds the claim on `key`, and takes it.
  Claim WaitForFreeLap(const std::string& key) const;
  std::optional<RaceLines> ReadLines(const std::string& key) const;
  void WriteLines(const std::string& key, const RaceLines& lines) const;

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

}  // namespace slipstream
