#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "telos/scenarios/sweep_spec.hpp"
#include "telos/scenarios/trial_status.hpp"

struct sqlite3;

namespace telos::scenarios {

/// One finished trial as stored: its key (cell, trial), seed, status and metrics.
struct TrialRecord {
  std::size_t cell = 0;
  std::size_t trial = 0;
  std::uint64_t seed = 0;
  TrialStatus status;  ///< stored as its documented text (`to_string`)
  /// (name, value) in the runner's order; a NaN is stored as NULL and reads back as NaN.
  std::vector<std::pair<std::string, double>> metrics;

  friend bool operator==(const TrialRecord&, const TrialRecord&) = default;
};

/// The sweep a database holds, as recorded when it was created.
struct StoredSweep {
  SweepSpec spec;
  std::string id;       ///< `spec.id()` at creation
  std::string version;  ///< telos version that created it
  std::string created;  ///< UTC creation time, ISO 8601 (metadata only)
};

/// How `ResultsDatabase::open_existing` opens a file: commands that only read it (a summary,
/// merge's inputs, replay) open it read-only, so a read-only file or folder works.
enum class DatabaseAccess : std::uint8_t { kReadOnly, kReadWrite };

/// A sweep's SQLite results file (schema in docs/sweep.md): tables `sweep`, `cells`, `trials`
/// and `metrics`, in WAL mode. Every `write_trials` call is one transaction, so a process
/// killed at any moment leaves exactly the trials of the committed calls. One object is used
/// from one thread at a time; other processes may read the file while it is written.
class ResultsDatabase {
 public:
  /// Opens `path`, creating the file and the schema when absent. Throws `telos::InputError`
  /// naming the file when it cannot be opened or is not a telos sweep database.
  [[nodiscard]] static ResultsDatabase open(const std::filesystem::path& path);
  /// Opens an existing database, read-only unless `access` says otherwise (a read-only database
  /// in a folder where SQLite cannot create its `-shm` file is read as immutable). Throws
  /// `telos::InputError` when it does not exist, cannot be read, or holds no sweep.
  [[nodiscard]] static ResultsDatabase open_existing(
      const std::filesystem::path& path, DatabaseAccess access = DatabaseAccess::kReadOnly);

  ResultsDatabase(ResultsDatabase&& other) noexcept;
  ResultsDatabase& operator=(ResultsDatabase&& other) noexcept;
  ResultsDatabase(const ResultsDatabase&) = delete;
  ResultsDatabase& operator=(const ResultsDatabase&) = delete;
  ~ResultsDatabase();

  /// Records `spec` as this database's sweep (with its cells), or, when the database already
  /// holds a sweep, checks that it is the same one. Throws `telos::InputError` naming the file
  /// and both sweep ids when it holds a different sweep.
  void begin_sweep(const SweepSpec& spec, std::string_view version);
  /// As `begin_sweep`, with the cells given explicitly instead of as the grid's product (a
  /// study's cells, docs/study.md): `cells[c]` are cell c's (key, value) pairs, stored with
  /// `axis` = their position in that list, and `cell_count` = `cells.size()`. The grid is
  /// recorded as given (it names the keys and values the cells use).
  void begin_sweep(const SweepSpec& spec, std::string_view version,
                   std::span<const std::vector<Override>> cells);
  /// The sweep this database holds, if any.
  [[nodiscard]] std::optional<StoredSweep> sweep() const;
  /// The (cell, trial) keys of every stored trial, in (cell, trial) order.
  [[nodiscard]] std::vector<std::pair<std::size_t, std::size_t>> completed_trials() const;
  /// The number of stored trials.
  [[nodiscard]] std::size_t trial_count() const;
  /// Stores `records` in one transaction (all or none). Throws `telos::InputError` when a
  /// record's key is already stored or a metric name repeats within a record.
  void write_trials(std::span<const TrialRecord> records);
  /// Every stored trial with its metrics, in (cell, trial) order, metrics in their stored order.
  [[nodiscard]] std::vector<TrialRecord> read_trials() const;
  /// Calls `visit(cell, trial, status)` for every stored trial, in (cell, trial) order, without
  /// holding them all in memory. Throws `telos::InputError` naming the row when a stored status
  /// is none of the documented texts (as `read_trials`).
  void for_each_trial(
      const std::function<void(std::size_t, std::size_t, const TrialStatus&)>& visit) const;
  /// Calls `visit(cell, trial, name, value)` for every stored metric, in (cell, trial, position)
  /// order (a NULL value as NaN), without holding them all in memory.
  void for_each_metric(
      const std::function<void(std::size_t, std::size_t, const std::string&, double)>& visit) const;
  /// Every distinct metric name, ordered by its first position in a trial's list, then by name.
  [[nodiscard]] std::vector<std::string> metric_names() const;
  /// The stored cells: for each cell in order, its overrides in axis order.
  [[nodiscard]] std::vector<std::vector<Override>> read_cells() const;
  /// A canonical text dump of the `cells`, `trials` and `metrics` tables (every column, rows in
  /// key order): equal dumps mean equal results.
  [[nodiscard]] std::string dump() const;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  /// The open SQLite connection, for tables that other code keeps beside the sweep's own (a
  /// study's subjects, docs/study.md). Never write the `sweep`, `cells`, `trials` or `metrics`
  /// tables through it.
  [[nodiscard]] sqlite3* connection() const { return db_; }

 private:
  ResultsDatabase(sqlite3* db, std::filesystem::path path);
  void exec(const char* sql) const;

  sqlite3* db_ = nullptr;
  std::filesystem::path path_;
};

}  // namespace telos::scenarios
