#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/stable_hash.h"

struct sqlite3;

namespace slipstream {

/// One race of a sweep as stored: what defines it (the key is a hash of all of it) and the score.
struct RaceRow {
  std::string key;  ///< hex hash of scenario_hash, strategy, params, version
  std::string scenario;
  std::string scenario_hash;
  std::optional<std::int64_t> seed;  ///< generated scenarios only
  std::string strategy;
  std::string params;  ///< canonical "key=value,key=value" (sorted), "" for the defaults
  std::string params_hash;
  std::string version;
  bool has_finished = false;
  double time = 0.0, raw_time = 0.0, contact_penalty = 0.0, track_limit_penalty = 0.0;
  int contacts = 0, overtakes = 0, npcs = 0;
  double avg_speed = 0.0, peak_speed = 0.0, distance = 0.0;
  double free_lap_time = 0.0, time_over_free_lap = 0.0;
  double wall_time = 0.0;  ///< s, the race command's own
  std::string host;
  std::string finished_at;  ///< UTC, ISO 8601
};

/// A race that gave no result: its child crashed, hung, exited non-zero or printed something that
/// is not a race's JSON. Stored so that the sweep goes on and a rerun of it skips the race
/// (`sweep --retry-errors` runs it again); a later result of the same race replaces it.
struct RaceError {
  std::string key, scenario, scenario_hash;
  std::optional<std::int64_t> seed;
  std::string strategy, params, params_hash, version;
  int exit_status = 0;     ///< the child's exit status (128 + the signal when one ended it)
  int signal = 0;          ///< the signal that ended the child, 0 when it exited
  bool timed_out = false;  ///< killed after the sweep's per-race timeout
  std::string message;     ///< the child's last stderr line, or why its output was unreadable
  double wall_time = 0.0;  ///< s, from start to end (or kill)
  std::string host;
  std::string failed_at;  ///< UTC, ISO 8601
};

/// "signal 11 (SIGSEGV): MESSAGE", "exit 2: MESSAGE".
std::string HowItEnded(const RaceError& error);

/// Where a job stands in the database.
enum class JobState { kFree, kClaimedByUs, kClaimedByOther, kFinished, kFailed };

/// The sweep's SQLite database: table `races` (one row per finished race, unique by key), `errors`
/// (one row per race that gave no result, unique by key) and `claims` (jobs being run: key, host,
/// pid, time). WAL journal and a busy timeout, so several
/// sweeps (or a sweep and a report) can use one file at once; every write is one transaction, so a
/// sweep killed at any moment leaves only whole rows. Throws InputError naming the file on open
/// errors and on a file that is not a slipstream results database.
class ResultsDb {
 public:
  explicit ResultsDb(const std::string& path);
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  /// Claims `key` for (host, pid) unless it is finished or claimed by a live process: a claim is
  /// stale when its process on this host no longer exists, or after `stale_after` seconds for
  /// another host's. A key with an error row is kFailed unless `retry_errors`. Returns the state
  /// after the attempt (kClaimedByUs: go ahead).
  JobState Claim(const std::string& key, const std::string& host, std::int64_t pid,
                 double stale_after = 6 * 3600.0, bool retry_errors = false);
  /// Stores the row, drops its claim and any error row of the key, in one transaction; a row
  /// already there is kept. Returns false when the key was already finished.
  bool Insert(const RaceRow& row);
  /// Stores (or replaces) the key's error row and drops its claim, in one transaction.
  void InsertError(const RaceError& error);
  std::vector<RaceError> Errors();
  /// Drops a claim without a result (the race failed or the sweep is stopping).
  void Release(const std::string& key);
  bool IsFinished(const std::string& key);
  std::vector<RaceRow> Rows();
  std::int64_t CountRows();
  /// PRAGMA integrity_check == "ok".
  bool IntegrityOk();
  const std::string& path() const { return path_; }

 private:
  void Exec(const char* sql);
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace slipstream
