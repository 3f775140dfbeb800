#include "telos/scenarios/results_database.hpp"

#include <sqlite3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <set>
#include <stdexcept>

#include "sqlite_statement.hpp"
#include "telos/core/check.hpp"
#include "telos/core/format_double.hpp"
#include "telos/core/input_error.hpp"

namespace telos::scenarios {

namespace {

// 'tels': marks the file as a telos sweep database (PRAGMA application_id).
constexpr int kApplicationId = 0x74656c73;
constexpr int kSchemaVersion = 1;

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS sweep (
  id TEXT NOT NULL,
  scenario_hash TEXT NOT NULL,
  grid TEXT NOT NULL,
  trials INTEGER NOT NULL,
  seed TEXT NOT NULL,
  cell_count INTEGER NOT NULL,
  version TEXT NOT NULL,
  created TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS cells (
  cell INTEGER NOT NULL,
  axis INTEGER NOT NULL,
  key TEXT NOT NULL,
  value TEXT NOT NULL,
  PRIMARY KEY (cell, axis)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS trials (
  cell INTEGER NOT NULL,
  trial INTEGER NOT NULL,
  seed INTEGER NOT NULL,
  status TEXT NOT NULL,
  PRIMARY KEY (cell, trial)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS metrics (
  cell INTEGER NOT NULL,
  trial INTEGER NOT NULL,
  position INTEGER NOT NULL,
  name TEXT NOT NULL,
  value REAL,
  PRIMARY KEY (cell, trial, name)
) WITHOUT ROWID;
)sql";

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string describe(const SweepSpec& spec, const std::string& id) {
  return "sweep " + id + " (scenario hash " + spec.scenario_hash + ", grid " + spec.grid.to_json() +
         ", " + std::to_string(spec.trials) + " trials per cell, seed " +
         std::to_string(spec.seed) + ")";
}

// A REAL as text for a dump: its shortest round-trip text (SQLite stores the 8 bytes, so the
// text reads back to the stored bits), NULL for NaN.
std::string sql_real(double v) { return std::isnan(v) ? "NULL" : format_double(v); }

}  // namespace

ResultsDatabase::ResultsDatabase(sqlite3* db, std::filesystem::path path)
    : db_(db), path_(std::move(path)) {}

ResultsDatabase::ResultsDatabase(ResultsDatabase&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), path_(std::move(other.path_)) {}

ResultsDatabase& ResultsDatabase::operator=(ResultsDatabase&& other) noexcept {
  if (this != &other) {
    sqlite3_close(db_);
    db_ = std::exchange(other.db_, nullptr);
    path_ = std::move(other.path_);
  }
  return *this;
}

ResultsDatabase::~ResultsDatabase() { sqlite3_close(db_); }

void ResultsDatabase::exec(const char* sql) const {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string what = message ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    throw std::runtime_error(path_.string() + ": SQLite: " + what);
  }
}

namespace {

// `path` as an SQLite URI that reads the file as immutable (no -wal or -shm file is needed).
std::string immutable_uri(const std::filesystem::path& path) {
  std::string uri = "file:";
  for (const char c : std::filesystem::absolute(path).string()) {
    if (c == '%' || c == '?' || c == '#') {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned char>(c));
      uri += hex;
    } else {
      uri += c;
    }
  }
  return uri + "?immutable=1";
}

sqlite3* open_or_throw(const std::string& name, int flags, const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(name.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string what = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw InputError({path.string()}, "cannot open the sweep database: " + what);
  }
  return db;
}

// Opens `path` for reading. Without a `-wal` file no connection is writing (a writer keeps it
// while open) and the main file holds every commit, so it is read as immutable: nothing is
// created beside it (a read-only WAL connection would leave `-wal` and `-shm` files behind).
// With a `-wal` file a writer may be at work and it is read live; when that cannot read (a
// folder where SQLite may not create the `-shm` file) it falls back to immutable.
sqlite3* open_read_only(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::exists(path.string() + "-wal", ec)) {
    sqlite3* db = open_or_throw(path.string(), SQLITE_OPEN_READONLY, path);
    if (sqlite3_exec(db, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) ==
        SQLITE_OK) {
      return db;
    }
    sqlite3_close(db);
  }
  return open_or_throw(immutable_uri(path), SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, path);
}

// Opens `path` with `flags` and checks that it is empty or a telos sweep database.
sqlite3* open_checked(const std::filesystem::path& path, int flags) {
  sqlite3* db = (flags & SQLITE_OPEN_READONLY) != 0 ? open_read_only(path)
                                                    : open_or_throw(path.string(), flags, path);
  sqlite3_busy_timeout(db, 10000);
  int application_id = -1;
  int table_count = -1;
  auto read_int = [](void* out, int, char** values, char**) {
    *static_cast<int*>(out) = values[0] ? std::atoi(values[0]) : 0;
    return 0;
  };
  if (sqlite3_exec(db, "PRAGMA application_id", read_int, &application_id, nullptr) != SQLITE_OK ||
      sqlite3_exec(db, "SELECT count(*) FROM sqlite_master", read_int, &table_count, nullptr) !=
          SQLITE_OK) {
    const std::string what = sqlite3_errmsg(db);
    sqlite3_close(db);
    throw InputError({path.string()}, "not a telos sweep database: " + what);
  }
  if (table_count > 0 && application_id != kApplicationId) {
    sqlite3_close(db);
    throw InputError({path.string()},
                     "not a telos sweep database (it holds other tables); use another --db");
  }
  return db;
}

}  // namespace

ResultsDatabase ResultsDatabase::open(const std::filesystem::path& path) {
  ResultsDatabase db(open_checked(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE), path);
  // WAL: a commit is one append to the log, and readers (progress monitors, the summary) never
  // block the writer. synchronous=NORMAL keeps every commit across a killed process; only a
  // power cut can lose the last commits, and never half a transaction.
  db.exec("PRAGMA journal_mode=WAL");
  db.exec("PRAGMA synchronous=NORMAL");
  db.exec("BEGIN IMMEDIATE");
  try {
    db.exec(kSchema);
    db.exec(("PRAGMA application_id=" + std::to_string(kApplicationId)).c_str());
    db.exec(("PRAGMA user_version=" + std::to_string(kSchemaVersion)).c_str());
    db.exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db.db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  return db;
}

ResultsDatabase ResultsDatabase::open_existing(const std::filesystem::path& path,
                                               DatabaseAccess access) {
  if (!std::filesystem::exists(path)) {
    throw InputError({path.string()}, "no such sweep database");
  }
  const int flags =
      access == DatabaseAccess::kReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE;
  ResultsDatabase db(open_checked(path, flags), path);
  int application_id = 0;
  {
    SqliteStatement s(db.db_, "PRAGMA application_id", path);
    if (s.step()) application_id = static_cast<int>(s.int_at(0));
  }
  if (application_id != kApplicationId || !db.sweep()) {
    throw InputError({path.string()}, "not a telos sweep database (no sweep recorded)");
  }
  return db;
}

std::optional<StoredSweep> ResultsDatabase::sweep() const {
  SqliteStatement s(
      db_, "SELECT id, scenario_hash, grid, trials, seed, version, created FROM sweep", path_);
  if (!s.step()) return std::nullopt;
  StoredSweep stored;
  stored.id = s.text_at(0);
  stored.spec.scenario_hash = s.text_at(1);
  stored.spec.grid = SweepGrid::from_json(s.text_at(2), path_.string() + ": sweep.grid");
  stored.spec.trials = static_cast<std::size_t>(s.int_at(3));
  stored.spec.seed = std::stoull(s.text_at(4));
  stored.version = s.text_at(5);
  stored.created = s.text_at(6);
  return stored;
}

void ResultsDatabase::begin_sweep(const SweepSpec& spec, std::string_view version) {
  std::vector<std::vector<Override>> cells;
  cells.reserve(spec.grid.cell_count());
  for (std::size_t c = 0; c < spec.grid.cell_count(); ++c) cells.push_back(spec.grid.cell(c));
  begin_sweep(spec, version, cells);
}

void ResultsDatabase::begin_sweep(const SweepSpec& spec, std::string_view version,
                                  std::span<const std::vector<Override>> cells) {
  TELOS_CHECK(spec.trials >= 1, "a sweep needs at least one trial per cell");
  const std::string id = spec.id();
  exec("BEGIN IMMEDIATE");
  try {
    if (const auto stored = sweep()) {
      exec("ROLLBACK");
      if (stored->id != id) {
        throw InputError({path_.string()}, "holds " + describe(stored->spec, stored->id) +
                                               ", not this command's " + describe(spec, id) +
                                               "; use another --db or remove the file");
      }
      return;
    }
    {
      SqliteStatement s(db_,
                        "INSERT INTO sweep (id, scenario_hash, grid, trials, seed, cell_count, "
                        "version, created) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                        path_);
      s.bind(1, id);
      s.bind(2, spec.scenario_hash);
      s.bind(3, spec.grid.to_json());
      s.bind(4, static_cast<std::int64_t>(spec.trials));
      s.bind(5, std::to_string(spec.seed));
      s.bind(6, static_cast<std::int64_t>(cells.size()));
      s.bind(7, std::string(version));
      s.bind(8, utc_now());
      s.step();
    }
    SqliteStatement s(db_, "INSERT INTO cells (cell, axis, key, value) VALUES (?, ?, ?, ?)", path_);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const auto& overrides = cells[c];
      for (std::size_t k = 0; k < overrides.size(); ++k) {
        s.bind(1, static_cast<std::int64_t>(c));
        s.bind(2, static_cast<std::int64_t>(k));
        s.bind(3, overrides[k].path);
        s.bind(4, overrides[k].value);
        s.step();
        s.reset();
      }
    }
    exec("COMMIT");
  } catch (...) {
    if (sqlite3_get_autocommit(db_) == 0) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<std::pair<std::size_t, std::size_t>> ResultsDatabase::completed_trials() const {
  SqliteStatement s(db_, "SELECT cell, trial FROM trials ORDER BY cell, trial", path_);
  std::vector<std::pair<std::size_t, std::size_t>> keys;
  while (s.step()) {
    keys.emplace_back(static_cast<std::size_t>(s.int_at(0)), static_cast<std::size_t>(s.int_at(1)));
  }
  return keys;
}

std::size_t ResultsDatabase::trial_count() const {
  SqliteStatement s(db_, "SELECT count(*) FROM trials", path_);
  s.step();
  return static_cast<std::size_t>(s.int_at(0));
}

void ResultsDatabase::write_trials(std::span<const TrialRecord> records) {
  for (const auto& r : records) {
    std::set<std::string_view> names;
    for (const auto& [name, value] : r.metrics) {
      if (!names.insert(name).second) {
        throw InputError({path_.string()}, "cell " + std::to_string(r.cell) + " trial " +
                                               std::to_string(r.trial) + ": metric '" + name +
                                               "' is reported twice");
      }
    }
  }
  exec("BEGIN IMMEDIATE");
  try {
    SqliteStatement trial(db_, "INSERT INTO trials (cell, trial, seed, status) VALUES (?, ?, ?, ?)",
                          path_);
    SqliteStatement metric(
        db_, "INSERT INTO metrics (cell, trial, position, name, value) VALUES (?, ?, ?, ?, ?)",
        path_);
    for (const auto& r : records) {
      trial.bind(1, static_cast<std::int64_t>(r.cell));
      trial.bind(2, static_cast<std::int64_t>(r.trial));
      trial.bind(3, static_cast<std::int64_t>(r.seed));
      trial.bind(4, to_string(r.status));
      try {
        trial.step();
      } catch (const std::runtime_error&) {
        if (trial.last_error() == SQLITE_CONSTRAINT) {
          throw InputError({path_.string()}, "cell " + std::to_string(r.cell) + " trial " +
                                                 std::to_string(r.trial) + " is already stored");
        }
        throw;
      }
      trial.reset();
      for (std::size_t i = 0; i < r.metrics.size(); ++i) {
        metric.bind(1, static_cast<std::int64_t>(r.cell));
        metric.bind(2, static_cast<std::int64_t>(r.trial));
        metric.bind(3, static_cast<std::int64_t>(i));
        metric.bind(4, r.metrics[i].first);
        metric.bind(5, r.metrics[i].second);
        metric.step();
        metric.reset();
      }
    }
    exec("COMMIT");
  } catch (...) {
    if (sqlite3_get_autocommit(db_) == 0) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<TrialRecord> ResultsDatabase::read_trials() const {
  std::vector<TrialRecord> records;
  {
    SqliteStatement s(db_, "SELECT cell, trial, seed, status FROM trials ORDER BY cell, trial",
                      path_);
    while (s.step()) {
      TrialRecord r;
      r.cell = static_cast<std::size_t>(s.int_at(0));
      r.trial = static_cast<std::size_t>(s.int_at(1));
      r.seed = static_cast<std::uint64_t>(s.int_at(2));
      r.status = parse_trial_status(s.text_at(3), path_.string() + ": trials row cell " +
                                                         std::to_string(r.cell) + " trial " +
                                                         std::to_string(r.trial));
      records.push_back(std::move(r));
    }
  }
  SqliteStatement s(
      db_, "SELECT cell, trial, name, value FROM metrics ORDER BY cell, trial, position", path_);
  std::size_t at = 0;
  while (s.step()) {
    const auto cell = static_cast<std::size_t>(s.int_at(0));
    const auto trial = static_cast<std::size_t>(s.int_at(1));
    while (at < records.size() &&
           std::pair(records[at].cell, records[at].trial) < std::pair(cell, trial)) {
      ++at;
    }
    // Metrics are written with their trial in one transaction: an orphan is a broken file.
    if (at == records.size() || records[at].cell != cell || records[at].trial != trial) {
      throw InputError({path_.string()}, "metrics of cell " + std::to_string(cell) + " trial " +
                                             std::to_string(trial) + " have no trials row");
    }
    records[at].metrics.emplace_back(s.text_at(2), s.double_at(3));
  }
  return records;
}

void ResultsDatabase::for_each_trial(
    const std::function<void(std::size_t, std::size_t, const TrialStatus&)>& visit) const {
  SqliteStatement s(db_, "SELECT cell, trial, status FROM trials ORDER BY cell, trial", path_);
  while (s.step()) {
    const auto cell = static_cast<std::size_t>(s.int_at(0));
    const auto trial = static_cast<std::size_t>(s.int_at(1));
    visit(cell, trial,
          parse_trial_status(s.text_at(2), path_.string() + ": trials row cell " +
                                               std::to_string(cell) + " trial " +
                                               std::to_string(trial)));
  }
}

void ResultsDatabase::for_each_metric(
    const std::function<void(std::size_t, std::size_t, const std::string&, double)>& visit) const {
  SqliteStatement s(
      db_, "SELECT cell, trial, name, value FROM metrics ORDER BY cell, trial, position", path_);
  while (s.step()) {
    visit(static_cast<std::size_t>(s.int_at(0)), static_cast<std::size_t>(s.int_at(1)),
          s.text_at(2), s.double_at(3));
  }
}

std::vector<std::string> ResultsDatabase::metric_names() const {
  SqliteStatement s(db_, "SELECT name FROM metrics GROUP BY name ORDER BY min(position), name",
                    path_);
  std::vector<std::string> names;
  while (s.step()) names.push_back(s.text_at(0));
  return names;
}

std::vector<std::vector<Override>> ResultsDatabase::read_cells() const {
  std::vector<std::vector<Override>> cells;
  std::size_t cell_count = 0;
  {
    SqliteStatement s(db_, "SELECT cell_count FROM sweep", path_);
    if (s.step()) cell_count = static_cast<std::size_t>(s.int_at(0));
  }
  cells.resize(cell_count);
  SqliteStatement s(db_, "SELECT cell, key, value FROM cells ORDER BY cell, axis", path_);
  while (s.step()) {
    const auto cell = static_cast<std::size_t>(s.int_at(0));
    if (cell >= cells.size()) {
      throw InputError({path_.string()},
                       "cells: cell " + std::to_string(cell) + " is beyond the sweep's cell count");
    }
    cells[cell].push_back({s.text_at(1), s.text_at(2)});
  }
  return cells;
}

std::string ResultsDatabase::dump() const {
  std::string out;
  {
    SqliteStatement s(db_, "SELECT cell, axis, key, value FROM cells ORDER BY cell, axis", path_);
    while (s.step()) {
      out += "cells|" + std::to_string(s.int_at(0)) + "|" + std::to_string(s.int_at(1)) + "|" +
             s.text_at(2) + "|" + s.text_at(3) + "\n";
    }
  }
  {
    SqliteStatement s(db_, "SELECT cell, trial, seed, status FROM trials ORDER BY cell, trial",
                      path_);
    while (s.step()) {
      out += "trials|" + std::to_string(s.int_at(0)) + "|" + std::to_string(s.int_at(1)) + "|" +
             std::to_string(s.int_at(2)) + "|" + s.text_at(3) + "\n";
    }
  }
  SqliteStatement s(
      db_, "SELECT cell, trial, position, name, value FROM metrics ORDER BY cell, trial, name",
      path_);
  while (s.step()) {
    out += "metrics|" + std::to_string(s.int_at(0)) + "|" + std::to_string(s.int_at(1)) + "|" +
           std::to_string(s.int_at(2)) + "|" + s.text_at(3) + "|" + sql_real(s.double_at(4)) + "\n";
  }
  return out;
}

}  // namespace telos::scenarios
