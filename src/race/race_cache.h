#pragma once

#include <filesystem>
#include <optional>
#include <string>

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
  /// Creates the directory; throws InputError when it cannot.
  explicit RaceCache(std::filesystem::path dir);

  std::optional<FreeLapEntry> ReadFreeLap(const std::string& key) const;
  void WriteFreeLap(const std::string& key, const FreeLapEntry& entry) const;
  std::optional<RaceLines> ReadLines(const std::string& key) const;
  void WriteLines(const std::string& key, const RaceLines& lines) const;

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

}  // namespace slipstream
