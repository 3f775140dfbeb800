#include "telos/scenarios/sweep_runner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstdio>
#include <mutex>
#include <set>

#include "scenarios/sweep/test_files.hpp"
#include "scenarios/sweep/toy_trial_runner.hpp"

namespace telos::scenarios {
namespace {

using ::testing::HasSubstr;
using testing::scratch_dir;
using testing::ToyOptions;
using testing::ToyTrialRunner;

SweepSpec toy_spec(const TrialRunner& runner, std::size_t trials = 6) {
  SweepSpec spec;
  spec.scenario_hash = runner.scenario_hash();
  spec.grid.add_axis(parse_grid_axis("inference.delta=0:0.5:3"));
  spec.grid.add_axis(parse_grid_axis("inference.beta=0,5"));
  spec.trials = trials;
  spec.seed = 2026;
  return spec;
}

SweepOptions quiet(std::size_t threads, std::size_t max_batch = 256) {
  SweepOptions options;
  options.threads = threads;
  options.max_batch = max_batch;
  options.progress_stream = nullptr;
  return options;
}

std::string run_and_dump(const TrialRunner& runner, const std::filesystem::path& path,
                         const SweepOptions& options) {
  auto db = ResultsDatabase::open(path);
  const auto report = run_sweep(runner, toy_spec(runner), db, options);
  EXPECT_EQ(report.total, 36u);
  EXPECT_EQ(report.ran, 36u);
  EXPECT_EQ(db.trial_count(), 36u);
  return db.dump();
}

TEST(SweepRunner, OneAndTwoThreadsStoreIdenticalTables) {
  // The delay makes the two workers finish out of order, and batches of 1 and 5 commit at
  // different points; the stored tables must not show any of it.
  const ToyTrialRunner runner(ToyOptions{.delay = std::chrono::microseconds(300)});
  const auto dir = scratch_dir();
  const std::string one = run_and_dump(runner, dir / "one.db", quiet(1));
  const std::string two = run_and_dump(runner, dir / "two.db", quiet(2, 1));
  const std::string two_batched = run_and_dump(runner, dir / "two5.db", quiet(2, 5));
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, two_batched);
  EXPECT_THAT(one, HasSubstr("metrics|5|5|0|toy.score|"));  // 36 trials x 4 metrics, all there
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 6 * 2 + 36 + 36 * 4);
}

// Records the (cell values, seed) of every call.
class RecordingRunner final : public TrialRunner {
 public:
  TrialOutcome run(const std::vector<Override>& cell, std::uint64_t seed) const override {
    std::lock_guard lock(mutex_);
    calls_.emplace_back(cell[0].value + "/" + cell[1].value, seed);
    return {TrialStatus::goal_reached(), {{"x", 1.0}}};
  }
  std::string scenario_hash() const override { return "rec"; }
  std::vector<std::pair<std::string, std::uint64_t>> calls() const {
    std::lock_guard lock(mutex_);
    return calls_;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::vector<std::pair<std::string, std::uint64_t>> calls_;
};

TEST(SweepRunner, EveryTrialGetsItsDerivedSeedAndItsCellValues) {
  const RecordingRunner runner;
  auto db = ResultsDatabase::open(scratch_dir() / "s.db");
  const auto spec = toy_spec(runner);
  (void)run_sweep(runner, spec, db, quiet(2));
  std::set<std::pair<std::string, std::uint64_t>> expected;
  for (std::size_t c = 0; c < 6; ++c) {
    const auto cell = spec.grid.cell(c);
    for (std::size_t t = 0; t < 6; ++t) {
      expected.emplace(cell[0].value + "/" + cell[1].value, trial_seed(2026, c, t));
    }
  }
  const auto calls = runner.calls();
  EXPECT_EQ(calls.size(), 36u);
  EXPECT_EQ(std::set(calls.begin(), calls.end()), expected);
  for (const auto& t : db.read_trials()) EXPECT_EQ(t.seed, trial_seed(2026, t.cell, t.trial));
}

TEST(SweepRunner, ResumesAfterARejectedCellWithoutRepeatingATrial) {
  const auto dir = scratch_dir();
  const ToyTrialRunner good;
  const std::string reference = run_and_dump(good, dir / "reference.db", quiet(2));

  // A runner that rejects delta=0.5 stops the sweep at cell 4 with the cell named, after
  // storing what finished (one FIFO worker: cells 0-3, 24 trials); the good runner then
  // completes the same database.
  const ToyTrialRunner picky(ToyOptions{.reject = "inference.delta=0.5"});
  auto db = ResultsDatabase::open(dir / "resumed.db");
  try {
    (void)run_sweep(picky, toy_spec(picky), db, quiet(1));
    FAIL() << "expected the rejection";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()),
                HasSubstr("--grid inference.delta: inference.delta: unknown key (sweep cell 4: "
                          "inference.delta=0.5, inference.beta=0)"));
  }
  const std::size_t partial = db.trial_count();
  EXPECT_EQ(partial, 24u);
  const auto report = run_sweep(good, toy_spec(good), db, quiet(2));
  EXPECT_EQ(report.already_done, partial);
  EXPECT_EQ(report.ran, 36u - partial);
  EXPECT_EQ(db.dump(), reference);
  // Once complete, a rerun runs nothing.
  EXPECT_EQ(run_sweep(good, toy_spec(good), db, quiet(2)).ran, 0u);
  EXPECT_EQ(db.dump(), reference);
}

TEST(SweepRunner, RefusesADatabaseOfAnotherSweep) {
  const ToyTrialRunner runner;
  auto db = ResultsDatabase::open(scratch_dir() / "s.db");
  (void)run_sweep(runner, toy_spec(runner, 2), db, quiet(1));
  const ToyTrialRunner other(ToyOptions{.hash = "another-scenario"});
  try {
    (void)run_sweep(other, toy_spec(other, 2), db, quiet(1));
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("holds sweep " + toy_spec(runner, 2).id()));
    EXPECT_THAT(std::string(e.what()), HasSubstr("scenario hash another-scenario"));
  }
  EXPECT_EQ(db.trial_count(), 12u);
}

TEST(SweepRunner, ATrialThatThrowsIsStoredAsAnErrorStatus) {
  const ToyTrialRunner runner(ToyOptions{.throw_on = "inference.delta=0.25"});
  auto db = ResultsDatabase::open(scratch_dir() / "s.db");
  const auto report = run_sweep(runner, toy_spec(runner, 3), db, quiet(2));
  EXPECT_EQ(report.ran, 18u);
  EXPECT_EQ(report.errored, 6u);  // cells 2 and 3 (delta 0.25, both betas) x 3 trials
  for (const auto& t : db.read_trials()) {
    if (t.cell == 2 || t.cell == 3) {
      EXPECT_EQ(t.status, TrialStatus::error("toy failure"));
      EXPECT_TRUE(t.metrics.empty());
    } else {
      EXPECT_NE(t.status.kind, TrialStatus::Kind::kError);
      EXPECT_EQ(t.metrics.size(), 4u);
    }
  }
}

TEST(SweepRunner, LineProgressPrintsOneLinePerCell) {
  const ToyTrialRunner runner;
  auto db = ResultsDatabase::open(scratch_dir() / "s.db");
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  auto options = quiet(2);
  options.progress_stream = out;
  options.progress_style = ProgressStyle::kLines;
  (void)run_sweep(runner, toy_spec(runner, 2), db, options);
  std::rewind(out);
  std::string text;
  for (int c = std::fgetc(out); c != EOF; c = std::fgetc(out)) text += static_cast<char>(c);
  std::fclose(out);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 6);
  EXPECT_THAT(text, HasSubstr("cell 6/6 done (inference.delta=0.5 inference.beta=5): "));
  EXPECT_THAT(text, HasSubstr("/12 trials, "));
}

// A resume trusts the stored rows only when they fit the sweep: a trial row outside it, a metric
// row without its trial, or a finished trial without metric rows is an error naming the file.
TEST(SweepRunner, ADatabaseThatDoesNotMatchItsSweepIsRefused) {
  const ToyTrialRunner runner;
  const auto dir = scratch_dir();
  std::string message;
  const auto tamper = [&](const std::string& name, const char* sql) {
    const auto path = dir / name;
    {
      auto db = ResultsDatabase::open(path);
      (void)run_sweep(runner, toy_spec(runner), db, quiet(1));
      ASSERT_EQ(sqlite3_exec(db.connection(), sql, nullptr, nullptr, nullptr), SQLITE_OK) << sql;
    }
    auto db = ResultsDatabase::open(path);
    try {
      (void)run_sweep(runner, toy_spec(runner), db, quiet(1));
      ADD_FAILURE() << "no error for " << sql;
    } catch (const InputError& e) {
      message = e.what();
    }
  };
  const std::string head = ": the database does not match its sweep of 6 cells x 6 trials: ";
  tamper("outside.db", "INSERT INTO trials VALUES (99, 0, 1, 'goal-reached')");
  EXPECT_EQ(message, (dir / "outside.db").string() + head + "cell 99 trial 0 lies outside it");
  tamper("orphan.db", "DELETE FROM trials WHERE cell = 2 AND trial = 3");
  EXPECT_EQ(message, (dir / "orphan.db").string() + head +
                         "cell 2 trial 3 has a metric row ('toy.score') but no trial row");
  tamper("bare.db", "DELETE FROM metrics WHERE cell = 4 AND trial = 1");
  EXPECT_EQ(message,
            (dir / "bare.db").string() + head + "cell 4 trial 1 is stored without its metric rows");
  // A stored status is read as a TrialStatus, not tested by its prefix: text that is none of the
  // documented forms is an error naming the row, ...
  tamper("status.db", "UPDATE trials SET status = 'errored' WHERE cell = 1 AND trial = 2");
  EXPECT_EQ(message, (dir / "status.db").string() +
                         ": trials row cell 1 trial 2: expected a trial status (goal-reached, "
                         "time-limit, interrupted, stopped: …, failed: … or error: …), got "
                         "'errored'");
}

// ... and an error status is the one kind stored without metric rows: the resume keeps it and
// runs nothing again.
TEST(SweepRunner, AStoredErrorStatusNeedsNoMetricRows) {
  const ToyTrialRunner runner;
  const auto path = scratch_dir() / "errored.db";
  {
    auto db = ResultsDatabase::open(path);
    (void)run_sweep(runner, toy_spec(runner), db, quiet(1));
    const char* sql =
        "UPDATE trials SET status = 'error: lost' WHERE cell = 4 AND trial = 1; "
        "DELETE FROM metrics WHERE cell = 4 AND trial = 1";
    ASSERT_EQ(sqlite3_exec(db.connection(), sql, nullptr, nullptr, nullptr), SQLITE_OK);
  }
  auto db = ResultsDatabase::open(path);
  const SweepReport again = run_sweep(runner, toy_spec(runner), db, quiet(1));
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(db.read_trials()[4 * 6 + 1].status, TrialStatus::error("lost"));
}

}  // namespace
}  // namespace telos::scenarios
