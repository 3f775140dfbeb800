#include "telos/scenarios/sweep_merge.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "scenarios/sweep/test_files.hpp"
#include "scenarios/sweep/toy_trial_runner.hpp"
#include "telos/scenarios/sweep_runner.hpp"
#include "telos/scenarios/sweep_shard.hpp"

namespace telos::scenarios {
namespace {

using ::testing::HasSubstr;
using testing::scratch_dir;
using testing::ToyTrialRunner;

// 3 x 2 cells x 5 trials = 30 trials: with 4 shards, shard sizes 8, 8, 7, 7.
SweepSpec merge_spec(const TrialRunner& runner, std::uint64_t seed = 77) {
  SweepSpec spec;
  spec.scenario_hash = runner.scenario_hash();
  spec.grid.add_axis(parse_grid_axis("inference.delta=0:0.5:3"));
  spec.grid.add_axis(parse_grid_axis("inference.beta=0,5"));
  spec.trials = 5;
  spec.seed = seed;
  return spec;
}

SweepOptions quiet(SweepShard shard = {}, std::size_t threads = 2) {
  SweepOptions options;
  options.threads = threads;
  options.progress_stream = nullptr;
  options.shard = shard;
  return options;
}

SweepReport run_into(const std::filesystem::path& path, const SweepSpec& spec,
                     const SweepOptions& options) {
  const ToyTrialRunner runner;
  auto db = ResultsDatabase::open(path);
  return run_sweep(runner, spec, db, options);
}

std::string dump_of(const std::filesystem::path& path) {
  return ResultsDatabase::open_existing(path).dump();
}

TEST(SweepShard, ParsesKOverNAndRefusesEverythingElse) {
  EXPECT_EQ(parse_shard("1/1"), (SweepShard{1, 1}));
  EXPECT_EQ(parse_shard("3/4"), (SweepShard{3, 4}));
  for (const char* bad : {"0/3", "4/3", "1/0", "1", "/3", "1/", "a/b", "1/3x", "-1/3", "1//3"}) {
    try {
      (void)parse_shard(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(std::string(e.what()),
                  HasSubstr("--shard: expected K/N with whole numbers 1 <= K <= N, got '" +
                            std::string(bad) + "'"));
    }
  }
}

TEST(SweepShard, ShardsPartitionTheTrialListByGlobalIndexModN) {
  // Trial t of cell c has index 5c + t; shard (i mod 4) + 1: cell 1 trial 2 is i = 7, shard 4.
  EXPECT_TRUE((SweepShard{4, 4}).contains(1, 2, 5));
  EXPECT_FALSE((SweepShard{3, 4}).contains(1, 2, 5));
  for (std::size_t i = 0; i < 30; ++i) {
    int owners = 0;
    for (std::size_t k = 1; k <= 4; ++k) owners += SweepShard{k, 4}.contains(i / 5, i % 5, 5);
    EXPECT_EQ(owners, 1) << i;
  }
}

TEST(SweepMerge, MergedShardsEqualASingleProcessRun) {
  const auto dir = scratch_dir();
  const ToyTrialRunner runner;
  const auto spec = merge_spec(runner);
  run_into(dir / "whole.db", spec, quiet({}, 1));
  std::vector<std::filesystem::path> shards;
  std::set<std::pair<std::size_t, std::size_t>> seen;
  for (std::size_t k = 1; k <= 4; ++k) {
    shards.push_back(dir / ("shard" + std::to_string(k) + ".db"));
    const auto report = run_into(shards.back(), spec, quiet({k, 4}));
    EXPECT_EQ(report.total, k <= 2 ? 8u : 7u);
    EXPECT_EQ(report.ran, report.total);
    for (const auto& key : ResultsDatabase::open_existing(shards.back()).completed_trials()) {
      EXPECT_EQ((key.first * 5 + key.second) % 4, k - 1);
      EXPECT_TRUE(seen.insert(key).second);
    }
  }
  EXPECT_EQ(seen.size(), 30u);
  // A shard run again resumes: nothing to do.
  EXPECT_EQ(run_into(shards[1], spec, quiet({2, 4})).already_done, 8u);

  const auto report = merge_databases(dir / "merged.db", shards);
  EXPECT_EQ(report.id, spec.id());
  EXPECT_EQ(report.written, 30u);
  EXPECT_TRUE(report.missing.empty());
  EXPECT_EQ(dump_of(dir / "merged.db"), dump_of(dir / "whole.db"));
  EXPECT_EQ(ResultsDatabase::open_existing(dir / "merged.db").sweep()->id, spec.id());

  // Merging again into the same output keeps it and adds nothing.
  const auto again = merge_databases(dir / "merged.db", shards);
  EXPECT_EQ(again.written, 0u);
  EXPECT_EQ(again.already_in_output, 30u);
  EXPECT_EQ(dump_of(dir / "merged.db"), dump_of(dir / "whole.db"));
}

TEST(SweepMerge, AShardResumedAfterAPartialRunCompletesIt) {
  const auto dir = scratch_dir();
  const ToyTrialRunner runner;
  const auto spec = merge_spec(runner);
  // Shard 1/2 holds 15 trials; a killed run leaves the first 7 of them, then it is resumed.
  run_into(dir / "full1.db", spec, quiet({1, 2}));
  auto rows = ResultsDatabase::open_existing(dir / "full1.db").read_trials();
  ASSERT_EQ(rows.size(), 15u);
  rows.resize(7);
  {
    auto db = ResultsDatabase::open(dir / "s1.db");
    db.begin_sweep(spec, "test");
    db.write_trials(rows);
  }
  const auto resumed = run_into(dir / "s1.db", spec, quiet({1, 2}));
  EXPECT_EQ(resumed.already_done, 7u);
  EXPECT_EQ(resumed.ran, 8u);
  EXPECT_EQ(dump_of(dir / "s1.db"), dump_of(dir / "full1.db"));
}

TEST(SweepMerge, RefusesShardsOfDifferentSweeps) {
  const auto dir = scratch_dir();
  const ToyTrialRunner runner;
  run_into(dir / "a.db", merge_spec(runner, 1), quiet({1, 2}));
  run_into(dir / "b.db", merge_spec(runner, 2), quiet({2, 2}));
  const std::vector<std::filesystem::path> inputs{dir / "a.db", dir / "b.db"};
  try {
    (void)merge_databases(dir / "out.db", inputs);
    ADD_FAILURE() << "merged two sweeps";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_THAT(what,
                HasSubstr((dir / "b.db").string() + ": holds sweep " + merge_spec(runner, 2).id()));
    EXPECT_THAT(what, HasSubstr("not sweep " + merge_spec(runner, 1).id()));
    EXPECT_THAT(what, HasSubstr("seed 2)"));
    EXPECT_THAT(what, HasSubstr("shards of different sweeps cannot be merged"));
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out.db"));
}

TEST(SweepMerge, ReportsDuplicateAndMissingTrials) {
  const auto dir = scratch_dir();
  const ToyTrialRunner runner;
  const auto spec = merge_spec(runner);
  for (std::size_t k = 1; k <= 3; ++k) {
    run_into(dir / ("s" + std::to_string(k) + ".db"), spec, quiet({k, 3}));
  }
  run_into(dir / "copy1.db", spec, quiet({1, 3}));
  // Shard 1 twice: its 10 trials (i = 0, 3, …, 27) are duplicates; i = 0 is cell 0 trial 0.
  const std::vector<std::filesystem::path> twice{dir / "s1.db", dir / "s2.db", dir / "s3.db",
                                                 dir / "copy1.db"};
  try {
    (void)merge_databases(dir / "out.db", twice);
    ADD_FAILURE() << "merged duplicates";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()),
                HasSubstr("10 trials are in more than one input (cell 0 trial 0 in " +
                          (dir / "s1.db").string() + " and " + (dir / "copy1.db").string()));
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out.db"));

  // Shard 2 of 3 left out: i = 1, 4, 7, … are missing: cell 0 trial 1, cell 0 trial 4, cell 1
  // trial 2, …
  const std::vector<std::filesystem::path> partial{dir / "s1.db", dir / "s3.db"};
  try {
    (void)merge_databases(dir / "out.db", partial);
    ADD_FAILURE() << "merged an incomplete set";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()),
                HasSubstr("10 of 30 trials of sweep " + spec.id() +
                          " are in no input (cell 0 trial 1, cell 0 trial 4, cell 1 trial 2"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("and 2 more); give every shard, or "
                                                 "--allow-incomplete"));
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out.db"));

  MergeOptions allow;
  allow.allow_incomplete = true;
  const auto report = merge_databases(dir / "out.db", partial, allow);
  EXPECT_EQ(report.written, 20u);
  ASSERT_EQ(report.missing.size(), 10u);
  EXPECT_EQ(report.missing[2], (std::pair<std::size_t, std::size_t>{1, 2}));
  // The missing shard merged later completes the file to the single-process tables.
  const std::vector<std::filesystem::path> rest{dir / "s2.db"};
  EXPECT_EQ(merge_databases(dir / "out.db", rest).written, 10u);
  run_into(dir / "whole.db", spec, quiet({}, 1));
  EXPECT_EQ(dump_of(dir / "out.db"), dump_of(dir / "whole.db"));
}

TEST(SweepMerge, RefusesTheOutputAsAnInput) {
  const auto dir = scratch_dir();
  const ToyTrialRunner runner;
  run_into(dir / "a.db", merge_spec(runner), quiet());
  const std::vector<std::filesystem::path> inputs{dir / "a.db"};
  EXPECT_THROW((void)merge_databases(dir / "a.db", inputs), InputError);
}

}  // namespace
}  // namespace telos::scenarios
