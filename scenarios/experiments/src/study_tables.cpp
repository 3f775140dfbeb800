#include "telos/scenarios/study_tables.hpp"

#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "sqlite_statement.hpp"
#include "telos/core/format_double.hpp"

namespace telos::scenarios {

namespace {

constexpr const char* kStudySchema = R"sql(
CREATE TABLE IF NOT EXISTS subjects (
  subject TEXT NOT NULL PRIMARY KEY,
  position INTEGER NOT NULL,
  grp TEXT NOT NULL,
  interface TEXT NOT NULL,
  profile TEXT NOT NULL,
  beta_star REAL,
  fit_log_loss REAL,
  default_log_loss REAL,
  evaluations INTEGER NOT NULL,
  trajectories INTEGER NOT NULL) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS subject_params (
  subject TEXT NOT NULL,
  key TEXT NOT NULL,
  value REAL NOT NULL,
  PRIMARY KEY (subject, key)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS subject_fit (
  subject TEXT NOT NULL,
  key TEXT NOT NULL,
  value REAL NOT NULL,
  PRIMARY KEY (subject, key)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS cross_log_loss (
  subject TEXT NOT NULL,
  beta_subject TEXT NOT NULL,
  beta REAL NOT NULL,
  log_loss REAL,
  trajectories INTEGER NOT NULL,
  PRIMARY KEY (subject, beta_subject)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS study_info (
  key TEXT NOT NULL PRIMARY KEY,
  value TEXT NOT NULL) WITHOUT ROWID;
)sql";

/// A statement on the study's connection; errors name the database file.
SqliteStatement query(const ResultsDatabase& db, const char* sql) {
  return SqliteStatement(db.connection(), sql, db.path());
}

void exec(const ResultsDatabase& db, const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db.connection(), sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string what = message ? message : sqlite3_errmsg(db.connection());
    sqlite3_free(message);
    throw std::runtime_error(db.path().string() + ": SQLite: " + what);
  }
}

/// Runs `body` in one transaction: all of it or nothing.
template <class F>
void transaction(const ResultsDatabase& db, F&& body) {
  exec(db, "BEGIN IMMEDIATE");
  try {
    body();
    exec(db, "COMMIT");
  } catch (...) {
    sqlite3_exec(db.connection(), "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

/// Inserts one (subject, key, value) row of `sql` per (key, value) of `values`.
template <class KeyValues>
void insert_values(const ResultsDatabase& db, const char* sql, const std::string& subject,
                   const KeyValues& values) {
  SqliteStatement q = query(db, sql);
  for (const auto& [key, value] : values) {
    q.bind(1, subject);
    q.bind(2, key);
    q.bind(3, value);
    q.step();
    q.reset();
  }
}

std::string text(double v) {
  if (std::isnan(v)) return "NULL";
  return format_double(v);
}

}  // namespace

StudyTables::StudyTables(const ResultsDatabase& db) : db_(&db) { exec(db, kStudySchema); }

void StudyTables::write_subject(const StudyPlan& plan, std::size_t subject,
                                const SubjectFit& fit) const {
  const Subject& s = plan.subjects.at(subject);
  transaction(*db_, [&] {
    SqliteStatement q =
        query(*db_,
              "INSERT INTO subjects (subject, position, grp, interface, profile, beta_star, "
              "fit_log_loss, default_log_loss, evaluations, trajectories) "
              "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    q.bind(1, s.id);
    q.bind(2, static_cast<std::int64_t>(subject));
    q.bind(3, plan.spec.groups[s.group].name);
    q.bind(4, plan.spec.interfaces[s.interface]);
    q.bind(5, plan.spec.groups[s.group].profile);
    q.bind(6, fit.beta_star);
    q.bind(7, fit.fit_log_loss);
    q.bind(8, fit.default_log_loss);
    q.bind(9, static_cast<std::int64_t>(fit.evaluations));
    q.bind(10, static_cast<std::int64_t>(fit.trajectories));
    q.step();
    insert_values(*db_, "INSERT INTO subject_params (subject, key, value) VALUES (?, ?, ?)", s.id,
                  s.params);
    insert_values(*db_, "INSERT INTO subject_fit (subject, key, value) VALUES (?, ?, ?)", s.id,
                  fit.parameters);
  });
}

std::optional<SubjectFit> StudyTables::read_subject(const std::string& id) const {
  SqliteStatement q =
      query(*db_,
            "SELECT beta_star, fit_log_loss, default_log_loss, evaluations, trajectories "
            "FROM subjects WHERE subject = ?");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  SubjectFit f;
  f.beta_star = q.double_at(0);
  f.fit_log_loss = q.double_at(1);
  f.default_log_loss = q.double_at(2);
  f.evaluations = static_cast<int>(q.int_at(3));
  f.trajectories = static_cast<std::size_t>(q.int_at(4));
  SqliteStatement p = query(*db_, "SELECT key, value FROM subject_fit WHERE subject = ?");
  p.bind(1, id);
  while (p.step()) f.parameters.emplace(p.text_at(0), p.double_at(1));
  return f;
}

void StudyTables::write_cross(const StudyPlan& plan, std::size_t subject,
                              const std::vector<double>& betas, const std::vector<double>& log_loss,
                              std::size_t trajectories) const {
  transaction(*db_, [&] {
    SqliteStatement q =
        query(*db_,
              "INSERT INTO cross_log_loss (subject, beta_subject, beta, log_loss, trajectories) "
              "VALUES (?, ?, ?, ?, ?)");
    for (std::size_t j = 0; j < plan.subjects.size(); ++j) {
      q.bind(1, plan.subjects.at(subject).id);
      q.bind(2, plan.subjects[j].id);
      q.bind(3, betas.at(j));
      q.bind(4, log_loss.at(j));
      q.bind(5, static_cast<std::int64_t>(trajectories));
      q.step();
      q.reset();
    }
  });
}

bool StudyTables::has_cross(const std::string& id) const {
  SqliteStatement q = query(*db_, "SELECT count(*) FROM cross_log_loss WHERE subject = ?");
  q.bind(1, id);
  return q.step() && q.int_at(0) > 0;
}

void StudyTables::set_info(const std::string& key, const std::string& value) const {
  transaction(*db_, [&] {
    SqliteStatement q = query(*db_, "INSERT OR REPLACE INTO study_info (key, value) VALUES (?, ?)");
    q.bind(1, key);
    q.bind(2, value);
    q.step();
  });
}

std::string StudyTables::dump() const {
  std::string out;
  {
    SqliteStatement q = query(*db_, "SELECT key, value FROM study_info ORDER BY key");
    while (q.step()) out += "study_info|" + q.text_at(0) + "|" + q.text_at(1) + "\n";
  }
  {
    SqliteStatement q =
        query(*db_,
              "SELECT subject, position, grp, interface, profile, beta_star, fit_log_loss, "
              "default_log_loss, evaluations, trajectories FROM subjects ORDER BY subject");
    while (q.step()) {
      out += "subjects|" + q.text_at(0) + "|" + std::to_string(q.int_at(1)) + "|" + q.text_at(2) +
             "|" + q.text_at(3) + "|" + q.text_at(4) + "|" + text(q.double_at(5)) + "|" +
             text(q.double_at(6)) + "|" + text(q.double_at(7)) + "|" + std::to_string(q.int_at(8)) +
             "|" + std::to_string(q.int_at(9)) + "\n";
    }
  }
  {
    SqliteStatement q =
        query(*db_, "SELECT subject, key, value FROM subject_params ORDER BY subject, key");
    while (q.step()) {
      out +=
          "subject_params|" + q.text_at(0) + "|" + q.text_at(1) + "|" + text(q.double_at(2)) + "\n";
    }
  }
  {
    SqliteStatement q =
        query(*db_, "SELECT subject, key, value FROM subject_fit ORDER BY subject, key");
    while (q.step()) {
      out += "subject_fit|" + q.text_at(0) + "|" + q.text_at(1) + "|" + text(q.double_at(2)) + "\n";
    }
  }
  SqliteStatement q =
      query(*db_,
            "SELECT subject, beta_subject, beta, log_loss, trajectories FROM cross_log_loss "
            "ORDER BY subject, beta_subject");
  while (q.step()) {
    out += "cross_log_loss|" + q.text_at(0) + "|" + q.text_at(1) + "|" + text(q.double_at(2)) +
           "|" + text(q.double_at(3)) + "|" + std::to_string(q.int_at(4)) + "\n";
  }
  return out;
}

}  // namespace telos::scenarios
