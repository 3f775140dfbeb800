// A prepared SQLite statement, finalised on scope exit: the one wrapper the sweep database and
// the study tables share (private to telos::scenarios).
#pragma once

#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

namespace telos::scenarios {

/// One statement on an open connection. Errors throw std::runtime_error naming the database
/// file ("PATH: SQLite: message"); NaN binds as NULL and NULL reads back as NaN.
class SqliteStatement {
 public:
  /// @pre `db` is open and outlives the statement.
  SqliteStatement(sqlite3* db, const char* sql, const std::filesystem::path& path)
      : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) fail();
  }
  ~SqliteStatement() { sqlite3_finalize(stmt_); }
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  void bind(int i, std::int64_t v) { sqlite3_bind_int64(stmt_, i, v); }
  void bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  }
  void bind(int i, double v) {
    if (std::isnan(v)) {
      sqlite3_bind_null(stmt_, i);
    } else {
      sqlite3_bind_double(stmt_, i, v);
    }
  }
  /// Steps once: true while a row is available. Throws on an error (its code: last_error()).
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    last_error_ = rc;
    fail();
  }
  /// Ready to run again with new bindings.
  void reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  [[nodiscard]] std::int64_t int_at(int i) const { return sqlite3_column_int64(stmt_, i); }
  [[nodiscard]] double double_at(int i) const {
    if (sqlite3_column_type(stmt_, i) == SQLITE_NULL) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    return sqlite3_column_double(stmt_, i);
  }
  [[nodiscard]] std::string text_at(int i) const {
    const auto* p = sqlite3_column_text(stmt_, i);
    return p ? std::string(reinterpret_cast<const char*>(p),
                           static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i)))
             : std::string();
  }
  /// The SQLite result code of the step that threw (SQLITE_OK before any).
  [[nodiscard]] int last_error() const { return last_error_; }

 private:
  [[noreturn]] void fail() const {
    throw std::runtime_error(path_.string() + ": SQLite: " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  std::filesystem::path path_;
  sqlite3_stmt* stmt_ = nullptr;
  int last_error_ = SQLITE_OK;
};

}  // namespace telos::scenarios
