#include "io/results_db.h"

#include <fmt/format.h>
#include <signal.h>
#include <sqlite3.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

#include "common/input_error.h"

namespace slipstream {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS races (
  key TEXT PRIMARY KEY,
  scenario TEXT NOT NULL, scenario_hash TEXT NOT NULL, seed INTEGER,
  strategy TEXT NOT NULL, params TEXT NOT NULL, params_hash TEXT NOT NULL, version TEXT NOT NULL,
  has_finished INTEGER NOT NULL, time REAL, raw_time REAL, contact_penalty REAL,
  track_limit_penalty REAL, contacts INTEGER, overtakes INTEGER, npcs INTEGER, avg_speed REAL,
  peak_speed REAL, distance REAL, free_lap_time REAL, time_over_free_lap REAL,
  wall_time REAL, host TEXT, finished_at TEXT);
CREATE TABLE IF NOT EXISTS errors (
  key TEXT PRIMARY KEY,
  scenario TEXT NOT NULL, scenario_hash TEXT NOT NULL, seed INTEGER,
  strategy TEXT NOT NULL, params TEXT NOT NULL, params_hash TEXT NOT NULL, version TEXT NOT NULL,
  exit_status INTEGER NOT NULL, signal INTEGER NOT NULL, timed_out INTEGER NOT NULL,
  message TEXT NOT NULL, wall_time REAL, host TEXT, failed_at TEXT);
CREATE TABLE IF NOT EXISTS claims (
  key TEXT PRIMARY KEY, host TEXT NOT NULL, pid INTEGER NOT NULL, claimed_at REAL NOT NULL);
)sql";

double Now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// A prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      throw std::runtime_error(fmt::format("sqlite: {}", sqlite3_errmsg(db)));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& Bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& Bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
  }
  Statement& Bind(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Statement& BindNull(int i) {
    sqlite3_bind_null(stmt_, i);
    return *this;
  }
  /// True while there is a row.
  bool Step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(fmt::format("sqlite: {}", sqlite3_errmsg(db_)));
  }
  std::string Text(int i) {
    const unsigned char* t = sqlite3_column_text(stmt_, i);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  double Double(int i) { return sqlite3_column_double(stmt_, i); }
  std::int64_t Int(int i) { return sqlite3_column_int64(stmt_, i); }
  bool IsNull(int i) { return sqlite3_column_type(stmt_, i) == SQLITE_NULL; }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// The columns 1-8 that `races` and `errors` share (RaceRow's and RaceError's members of the same
// names): key, scenario, scenario_hash, seed, strategy, params, params_hash, version.
template <class Race>
void BindIdentity(Statement& insert, const Race& r) {
  insert.Bind(1, r.key).Bind(2, r.scenario).Bind(3, r.scenario_hash);
  if (r.seed) {
    insert.Bind(4, *r.seed);
  } else {
    insert.BindNull(4);
  }
  insert.Bind(5, r.strategy).Bind(6, r.params).Bind(7, r.params_hash).Bind(8, r.version);
}

template <class Race>
void ReadIdentity(Statement& select, Race& r) {
  r.key = select.Text(0);
  r.scenario = select.Text(1);
  r.scenario_hash = select.Text(2);
  if (!select.IsNull(3)) r.seed = select.Int(3);
  r.strategy = select.Text(4);
  r.params = select.Text(5);
  r.params_hash = select.Text(6);
  r.version = select.Text(7);
}

// One statement of the set-up, tried again while SQLite says the file is busy. Two sweeps opening
// one new file at once: SQLite answers a lock it cannot wait for without risking a deadlock (a
// read turning into a write while another connection writes: setting WAL, creating the tables)
// with SQLITE_BUSY at once, past the busy handler. The set-up is idempotent.
void ExecSetUp(sqlite3* db, const char* sql, std::chrono::steady_clock::time_point deadline) {
  while (true) {
    char* error = nullptr;
    const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &error);
    const std::string message = error ? error : (rc == SQLITE_OK ? "" : sqlite3_errstr(rc));
    sqlite3_free(error);
    if (rc == SQLITE_OK) return;
    if ((rc & 0xff) != SQLITE_BUSY || std::chrono::steady_clock::now() >= deadline) {
      throw std::runtime_error(fmt::format("sqlite: {}", message));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

ResultsDb::ResultsDb(const std::string& path) : path_(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(fmt::format("{}: cannot open the results database: {}", path, message));
  }
  constexpr int kBusyTimeoutMs = 60000;
  sqlite3_busy_timeout(db_, kBusyTimeoutMs);
  try {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(kBusyTimeoutMs);
    for (const char* sql : {"PRAGMA journal_mode=WAL", "PRAGMA synchronous=NORMAL", kSchema}) {
      ExecSetUp(db_, sql, deadline);
    }
    // A file written by something else: the races table must have our columns.
    Statement check(db_,
                    "SELECT key, scenario_hash, params_hash, time_over_free_lap FROM races "
                    "LIMIT 0");
    check.Step();
  } catch (const std::exception& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(fmt::format("{}: not a slipstream results database ({})", path, e.what()));
  }
}

ResultsDb::~ResultsDb() { sqlite3_close(db_); }

void ResultsDb::Exec(const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw std::runtime_error(fmt::format("sqlite: {}", message));
  }
}

JobState ResultsDb::Claim(const std::string& key, const std::string& host, std::int64_t pid,
                          double stale_after, bool retry_errors) {
  // BEGIN IMMEDIATE takes the write lock first: check-then-claim is atomic across processes.
  Exec("BEGIN IMMEDIATE");
  try {
    JobState state = JobState::kFree;
    {
      Statement finished(db_, "SELECT 1 FROM races WHERE key = ?");
      if (finished.Bind(1, key).Step()) state = JobState::kFinished;
    }
    if (state == JobState::kFree && !retry_errors) {
      Statement failed(db_, "SELECT 1 FROM errors WHERE key = ?");
      if (failed.Bind(1, key).Step()) state = JobState::kFailed;
    }
    if (state == JobState::kFree) {
      Statement claim(db_, "SELECT host, pid, claimed_at FROM claims WHERE key = ?");
      if (claim.Bind(1, key).Step()) {
        const std::string owner_host = claim.Text(0);
        const std::int64_t owner_pid = claim.Int(1);
        const double age = Now() - claim.Double(2);
        bool alive = true;
        if (owner_host == host) {
          alive = owner_pid == pid || kill(static_cast<pid_t>(owner_pid), 0) == 0 || errno != ESRCH;
        } else {
          alive = age < stale_after;
        }
        if (owner_host == host && owner_pid == pid) {
          state = JobState::kClaimedByUs;
        } else if (alive) {
          state = JobState::kClaimedByOther;
        }
      }
    }
    if (state == JobState::kFree) {
      Statement insert(db_,
                       "INSERT OR REPLACE INTO claims(key, host, pid, claimed_at) "
                       "VALUES (?, ?, ?, ?)");
      insert.Bind(1, key).Bind(2, host).Bind(3, pid).Bind(4, Now()).Step();
      state = JobState::kClaimedByUs;
    }
    Exec("COMMIT");
    return state;
  } catch (...) {
    Exec("ROLLBACK");
    throw;
  }
}

bool ResultsDb::Insert(const RaceRow& r) {
  Exec("BEGIN IMMEDIATE");
  try {
    Statement insert(db_,
                     "INSERT OR IGNORE INTO races VALUES "
                     "(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    BindIdentity(insert, r);
    insert.Bind(9, std::int64_t{r.has_finished ? 1 : 0}).Bind(10, r.time).Bind(11, r.raw_time);
    insert.Bind(12, r.contact_penalty).Bind(13, r.track_limit_penalty);
    insert.Bind(14, std::int64_t{r.contacts}).Bind(15, std::int64_t{r.overtakes});
    insert.Bind(16, std::int64_t{r.npcs}).Bind(17, r.avg_speed).Bind(18, r.peak_speed);
    insert.Bind(19, r.distance).Bind(20, r.free_lap_time).Bind(21, r.time_over_free_lap);
    insert.Bind(22, r.wall_time).Bind(23, r.host).Bind(24, r.finished_at);
    insert.Step();
    const bool added = sqlite3_changes(db_) > 0;
    Statement release(db_, "DELETE FROM claims WHERE key = ?");
    release.Bind(1, r.key).Step();
    Statement retried(db_, "DELETE FROM errors WHERE key = ?");
    retried.Bind(1, r.key).Step();
    Exec("COMMIT");
    return added;
  } catch (...) {
    Exec("ROLLBACK");
    throw;
  }
}

std::string HowItEnded(const RaceError& e) {
  if (e.signal > 0) {
    const char* name = sigabbrev_np(e.signal);
    return fmt::format("signal {} (SIG{}): {}", e.signal, name ? name : "?", e.message);
  }
  return fmt::format("exit {}: {}", e.exit_status, e.message);
}

void ResultsDb::InsertError(const RaceError& e) {
  Exec("BEGIN IMMEDIATE");
  try {
    Statement insert(db_, "INSERT OR REPLACE INTO errors VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    BindIdentity(insert, e);
    insert.Bind(9, std::int64_t{e.exit_status}).Bind(10, std::int64_t{e.signal});
    insert.Bind(11, std::int64_t{e.timed_out ? 1 : 0}).Bind(12, e.message);
    insert.Bind(13, e.wall_time).Bind(14, e.host).Bind(15, e.failed_at);
    insert.Step();
    Statement release(db_, "DELETE FROM claims WHERE key = ?");
    release.Bind(1, e.key).Step();
    Exec("COMMIT");
  } catch (...) {
    Exec("ROLLBACK");
    throw;
  }
}

std::vector<RaceError> ResultsDb::Errors() {
  std::vector<RaceError> errors;
  Statement select(db_, "SELECT * FROM errors ORDER BY strategy, params, scenario_hash");
  while (select.Step()) {
    RaceError e;
    ReadIdentity(select, e);
    e.exit_status = static_cast<int>(select.Int(8));
    e.signal = static_cast<int>(select.Int(9));
    e.timed_out = select.Int(10) != 0;
    e.message = select.Text(11);
    e.wall_time = select.Double(12);
    e.host = select.Text(13);
    e.failed_at = select.Text(14);
    errors.push_back(std::move(e));
  }
  return errors;
}

void ResultsDb::Release(const std::string& key) {
  Statement release(db_, "DELETE FROM claims WHERE key = ?");
  release.Bind(1, key).Step();
}

bool ResultsDb::IsFinished(const std::string& key) {
  Statement finished(db_, "SELECT 1 FROM races WHERE key = ?");
  return finished.Bind(1, key).Step();
}

std::int64_t ResultsDb::CountRows() {
  Statement count(db_, "SELECT COUNT(*) FROM races");
  count.Step();
  return count.Int(0);
}

bool ResultsDb::IntegrityOk() {
  Statement check(db_, "PRAGMA integrity_check");
  return check.Step() && check.Text(0) == "ok";
}

std::vector<RaceRow> ResultsDb::Rows() {
  std::vector<RaceRow> rows;
  Statement select(db_, "SELECT * FROM races ORDER BY strategy, params, scenario_hash");
  while (select.Step()) {
    RaceRow r;
    ReadIdentity(select, r);
    r.has_finished = select.Int(8) != 0;
    r.time = select.Double(9);
    r.raw_time = select.Double(10);
    r.contact_penalty = select.Double(11);
    r.track_limit_penalty = select.Double(12);
    r.contacts = static_cast<int>(select.Int(13));
    r.overtakes = static_cast<int>(select.Int(14));
    r.npcs = static_cast<int>(select.Int(15));
    r.avg_speed = select.Double(16);
    r.peak_speed = select.Double(17);
    r.distance = select.Double(18);
    r.free_lap_time = select.Double(19);
    r.time_over_free_lap = select.Double(20);
    r.wall_time = select.Double(21);
    r.host = select.Text(22);
    r.finished_at = select.Text(23);
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace slipstream
