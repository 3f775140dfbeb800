#include "telos/scenarios/results_database.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "scenarios/sweep/test_files.hpp"
#include "support/input_error_text.hpp"
#include "telos/core/format_double.hpp"

namespace telos::scenarios {
namespace {

using ::testing::HasSubstr;
using testing::scratch_dir;

using telos::test::error_of;

SweepSpec spec_with_seed(std::uint64_t seed) {
  SweepSpec spec;
  spec.scenario_hash = "hash-1";
  spec.grid.add_axis(parse_grid_axis("inference.delta=0,0.1"));
  spec.grid.add_axis(parse_grid_axis("inference.beta=1,2,3"));
  spec.trials = 4;
  spec.seed = seed;
  return spec;
}

TrialRecord record(std::size_t cell, std::size_t trial, double value) {
  return {
      cell, trial, 1000 * cell + trial, TrialStatus::goal_reached(), {{"b.metric", value}, {"a.metric", 2.0}}};
}

TEST(ResultsDatabase, StoresTheSweepAndItsCells) {
  const auto path = scratch_dir() / "s.db";
  auto db = ResultsDatabase::open(path);
  EXPECT_FALSE(db.sweep());
  db.begin_sweep(spec_with_seed(5), "0.1.0");
  const auto stored = db.sweep();
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->spec, spec_with_seed(5));
  EXPECT_EQ(stored->id, spec_with_seed(5).id());
  EXPECT_EQ(stored->version, "0.1.0");
  EXPECT_EQ(stored->created.size(), 20u);  // 2026-12-13T08:00:00Z
  const auto cells = db.read_cells();
  ASSERT_EQ(cells.size(), 6u);
  // Cell 4 = delta index 1, beta index 1 (last axis fastest).
  ASSERT_EQ(cells[4].size(), 2u);
  EXPECT_EQ(cells[4][0].path, "inference.delta");
  EXPECT_EQ(cells[4][0].value, "0.1");
  EXPECT_EQ(cells[4][1].value, "2");
  // The same sweep again is accepted and changes nothing.
  db.begin_sweep(spec_with_seed(5), "0.1.0");
  EXPECT_EQ(db.read_cells().size(), 6u);
}

TEST(ResultsDatabase, TrialsRoundTripInKeyOrderWithNaNAsNull) {
  const auto path = scratch_dir() / "s.db";
  {
    auto db = ResultsDatabase::open(path);
    db.begin_sweep(spec_with_seed(5), "v");
    const std::vector<TrialRecord> first{record(3, 1, 0.25), record(0, 2, -1.5)};
    db.write_trials(first);
    TrialRecord nan_record = record(0, 0, std::numeric_limits<double>::quiet_NaN());
    nan_record.status = TrialStatus::error("boom");
    db.write_trials(std::span(&nan_record, 1));
  }
  auto db = ResultsDatabase::open_existing(path);
  const auto trials = db.read_trials();
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[0].cell, 0u);
  EXPECT_EQ(trials[0].trial, 0u);
  EXPECT_EQ(trials[0].status, TrialStatus::error("boom"));
  EXPECT_TRUE(std::isnan(trials[0].metrics[0].second));
  EXPECT_EQ(trials[1], record(0, 2, -1.5));  // metrics keep their reported order (b before a)
  EXPECT_EQ(trials[2], record(3, 1, 0.25));
  EXPECT_EQ(db.trial_count(), 3u);
  const std::vector<std::pair<std::size_t, std::size_t>> keys{{0, 0}, {0, 2}, {3, 1}};
  EXPECT_EQ(db.completed_trials(), keys);
  EXPECT_THAT(db.dump(), HasSubstr("trials|0|2|2|goal-reached\n"));
  EXPECT_THAT(db.dump(), HasSubstr("metrics|0|0|0|b.metric|NULL\n"));
  EXPECT_THAT(db.dump(), HasSubstr("metrics|3|1|0|b.metric|0.25\n"));
}

// SQLite stores a REAL as its 8 bytes: every double comes back bit for bit, and the dump writes
// it with the project's one shortest round-trip formatter (format_double), whose text reads back
// to those same bits. -0 is stored as the integer 0 (SQLite keeps integral REALs as integers)
// and comes back +0, which is what format_double writes for it too.
TEST(ResultsDatabase, RealsReadBackBitForBitAndTheDumpWritesTheirShortestText) {
  const std::vector<double> values = {0.1,
                                      1.0 / 3.0,
                                      -1.5,
                                      1e300,
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::min(),
                                      std::numeric_limits<double>::denorm_min(),
                                      123456789.123,
                                      std::nextafter(1.0, 2.0),
                                      -0.0};
  const auto path = scratch_dir() / "reals.db";
  {
    auto db = ResultsDatabase::open(path);
    db.begin_sweep(spec_with_seed(5), "v");
    std::vector<TrialRecord> records;
    for (std::size_t i = 0; i < values.size(); ++i) records.push_back(record(0, i, values[i]));
    db.write_trials(records);
  }
  const auto db = ResultsDatabase::open_existing(path);
  const auto trials = db.read_trials();
  ASSERT_EQ(trials.size(), values.size());
  const std::string dump = db.dump();
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double back = trials[i].metrics[0].second;
    const double expected = values[i] == 0.0 ? 0.0 : values[i];  // -0 reads back as +0
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(expected)) << i;
    const std::string line = "metrics|0|" + std::to_string(i) + "|0|b.metric|";
    const auto at = dump.find(line);
    ASSERT_NE(at, std::string::npos) << i;
    const std::string text = dump.substr(at + line.size(), dump.find('\n', at) - at - line.size());
    EXPECT_EQ(text, format_double(back)) << i;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(std::strtod(text.c_str(), nullptr)),
              std::bit_cast<std::uint64_t>(back))
        << i << ": " << text;
  }
  EXPECT_THAT(dump, HasSubstr("metrics|0|0|0|b.metric|0.1\n"));  // %.17g: 0.10000000000000001
  EXPECT_THAT(dump, HasSubstr("metrics|0|9|0|b.metric|0\n"));
}

TEST(ResultsDatabase, ABatchWithADuplicateStoresNothing) {
  auto db = ResultsDatabase::open(scratch_dir() / "s.db");
  db.begin_sweep(spec_with_seed(5), "v");
  const std::vector<TrialRecord> first{record(1, 1, 1.0)};
  db.write_trials(first);
  const std::vector<TrialRecord> second{record(2, 0, 1.0), record(1, 1, 3.0)};
  EXPECT_THAT(error_of([&] { db.write_trials(second); }),
              HasSubstr("cell 1 trial 1 is already stored"));
  EXPECT_EQ(db.trial_count(), 1u);  // record (2, 0) was rolled back with its batch
  EXPECT_EQ(db.read_trials()[0].metrics[0].second, 1.0);
  TrialRecord twice = record(4, 0, 1.0);
  twice.metrics.emplace_back("a.metric", 3.0);
  EXPECT_THAT(error_of([&] { db.write_trials(std::span(&twice, 1)); }),
              HasSubstr("metric 'a.metric' is reported twice"));
}

TEST(ResultsDatabase, RefusesADifferentSweep) {
  const auto path = scratch_dir() / "s.db";
  auto db = ResultsDatabase::open(path);
  db.begin_sweep(spec_with_seed(5), "v");
  const std::string message = error_of([&] { db.begin_sweep(spec_with_seed(6), "v"); });
  EXPECT_THAT(message, HasSubstr(path.string() + ": holds sweep " + spec_with_seed(5).id()));
  EXPECT_THAT(message, HasSubstr("not this command's sweep " + spec_with_seed(6).id()));
  EXPECT_THAT(message, HasSubstr("use another --db or remove the file"));
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_EQ(db.sweep()->spec.seed, 5u);
}

TEST(ResultsDatabase, RefusesFilesThatAreNotSweepDatabases) {
  const auto dir = scratch_dir();
  EXPECT_THAT(error_of([&] { (void)ResultsDatabase::open_existing(dir / "none.db"); }),
              HasSubstr("none.db: no such sweep database"));
  {
    std::ofstream text(dir / "text.db");
    text << "this is not SQLite, but long enough to have a header of sorts........\n";
  }
  EXPECT_THAT(error_of([&] { (void)ResultsDatabase::open(dir / "text.db"); }),
              HasSubstr("not a telos sweep database"));
  sqlite3* other = nullptr;
  ASSERT_EQ(sqlite3_open((dir / "other.db").c_str(), &other), SQLITE_OK);
  sqlite3_exec(other, "CREATE TABLE t (x)", nullptr, nullptr, nullptr);
  sqlite3_close(other);
  EXPECT_THAT(error_of([&] { (void)ResultsDatabase::open(dir / "other.db"); }),
              HasSubstr("other.db: not a telos sweep database (it holds other tables)"));
  (void)ResultsDatabase::open(dir / "empty.db");  // schema only, no sweep yet
  EXPECT_THAT(error_of([&] { (void)ResultsDatabase::open_existing(dir / "empty.db"); }),
              HasSubstr("no sweep recorded"));
}

// Reading commands (a summary, merge's inputs, replay) open a database read-only: they never
// write it, so a read-only file or folder works for them.
TEST(ResultsDatabase, OpenExistingReadsWithoutWriteAccess) {
  const auto path = scratch_dir() / "s.db";
  {
    auto db = ResultsDatabase::open(path);
    db.begin_sweep(spec_with_seed(5), "v");
    const std::vector<TrialRecord> first{record(0, 0, 0.5)};
    db.write_trials(first);
  }
  auto reader = ResultsDatabase::open_existing(path);
  EXPECT_EQ(reader.trial_count(), 1u);
  // Nothing is created beside a database that is only read.
  EXPECT_FALSE(std::filesystem::exists(path.string() + "-wal"));
  EXPECT_FALSE(std::filesystem::exists(path.string() + "-shm"));
  const std::vector<TrialRecord> more{record(1, 0, 0.5)};
  std::string message;
  try {
    reader.write_trials(more);
  } catch (const std::exception& e) {
    message = e.what();
  }
  EXPECT_THAT(message, HasSubstr("readonly database"));
  auto writer = ResultsDatabase::open_existing(path, DatabaseAccess::kReadWrite);
  writer.write_trials(more);
  EXPECT_EQ(writer.trial_count(), 2u);
}

}  // namespace
}  // namespace telos::scenarios
