#include "telos/scenarios/sweep_summary.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "scenarios/sweep/test_files.hpp"
#include "telos/core/input_error.hpp"

namespace telos::scenarios {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(SweepSummary, StudentTQuantilesMatchTheTable) {
  // Two-sided 95 % factors t_{0.975, v} from a standard t table.
  EXPECT_NEAR(student_t_975(1), 12.706204736, 1e-8);
  EXPECT_NEAR(student_t_975(2), 4.302652730, 1e-8);
  EXPECT_NEAR(student_t_975(3), 3.182446305, 1e-8);
  EXPECT_NEAR(student_t_975(5), 2.570581837, 1e-8);
  EXPECT_NEAR(student_t_975(10), 2.228138852, 1e-8);
  EXPECT_NEAR(student_t_975(30), 2.042272456, 1e-8);
  EXPECT_NEAR(student_t_975(100), 1.983971518, 1e-8);
  EXPECT_NEAR(student_t_975(1000), 1.962339081, 1e-8);
}

TEST(SweepSummary, MeanAndIntervalWorkedByHand) {
  // {1, 2, 3, 4}: mean 2.5; squares 2.25 + 0.25 + 0.25 + 2.25 = 5, sd = sqrt(5/3) = 1.2909944;
  // half-width = t_{0.975,3} sd / sqrt(4) = 3.1824463 * 1.2909944 / 2 = 2.0542603.
  const auto s = summarize_values("x", {1.0, 2.0, kNaN, 3.0, 4.0});
  EXPECT_EQ(s.count, 4u);  // the NaN is left out
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sd, 1.2909944487, 1e-9);
  EXPECT_NEAR(s.half_width, 2.0542602568, 1e-9);
  const auto one = summarize_values("x", {7.0});
  EXPECT_EQ(one.count, 1u);
  EXPECT_EQ(one.mean, 7.0);
  EXPECT_TRUE(std::isnan(one.half_width));
  EXPECT_TRUE(std::isnan(summarize_values("x", {}).mean));
}

class SummaryOfADatabase : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = testing::scratch_dir() / "s.db";
    auto db = ResultsDatabase::open(path_);
    SweepSpec spec;
    spec.scenario_hash = "h";
    spec.grid.add_axis(parse_grid_axis("inference.beta=1,20,30"));
    spec.trials = 4;
    spec.seed = 3;
    db.begin_sweep(spec, "9.9");
    // Cell 0: x = 1..4, y = 10 except a NaN; cell 1: one trial, x = 5, no y; cell 2: none.
    std::vector<TrialRecord> records{
        {0, 0, 11, TrialStatus::goal_reached(), {{"x", 1.0}, {"y", 10.0}}},
        {0, 1, 12, TrialStatus::goal_reached(), {{"x", 2.0}, {"y", kNaN}}},
        {0, 2, 13, TrialStatus::time_limit(), {{"x", 3.0}, {"y", 10.0}}},
        {0, 3, 14, TrialStatus::goal_reached(), {{"x", 4.0}, {"y", 10.0}}},
        {1, 0, 15, TrialStatus::goal_reached(), {{"x", 5.0}}},
    };
    db.write_trials(records);
  }
  std::filesystem::path path_;
};

TEST_F(SummaryOfADatabase, SummarisesEachCell) {
  const auto summary = summarize(ResultsDatabase::open_existing(path_));
  ASSERT_EQ(summary.cells.size(), 3u);
  const auto& c0 = summary.cells[0];
  EXPECT_EQ(c0.trials, 4u);
  ASSERT_EQ(c0.metrics.size(), 2u);
  EXPECT_EQ(c0.metrics[0].name, "x");
  EXPECT_NEAR(c0.metrics[0].half_width, 2.0542602568, 1e-9);
  EXPECT_EQ(c0.metrics[1].count, 3u);
  EXPECT_EQ(c0.metrics[1].mean, 10.0);
  EXPECT_EQ(c0.metrics[1].half_width, 0.0);
  const std::vector<std::pair<std::string, std::size_t>> statuses{{"goal-reached", 3},
                                                                  {"time-limit", 1}};
  EXPECT_EQ(c0.statuses, statuses);
  const auto& c1 = summary.cells[1];
  EXPECT_EQ(c1.values[0].value, "20");
  EXPECT_EQ(c1.metrics[0].mean, 5.0);
  EXPECT_EQ(c1.metrics[1].count, 0u);
  const auto& c2 = summary.cells[2];
  EXPECT_EQ(c2.trials, 0u);
  ASSERT_EQ(c2.metrics.size(), 2u);
  EXPECT_EQ(c2.metrics[0].count, 0u);
}

TEST_F(SummaryOfADatabase, PrintsAnAlignedTable) {
  std::ostringstream out;
  print_summary_table(out, summarize(ResultsDatabase::open_existing(path_)));
  const std::string text = out.str();
  // 2.5 -/+ 2.0542603 = 0.44574, 4.55426.
  EXPECT_THAT(text, HasSubstr("cell  inference.beta  metric  n  mean  95% low  95% high\n"
                              "   0  1               x       4   2.5  0.44574   4.55426\n"
                              "   0  1               y       3    10       10        10\n"
                              "   1  20              x       1     5        -         -\n"
                              "   1  20              y       0     -        -         -\n"
                              "\nstatuses\n"));
  EXPECT_THAT(text, HasSubstr("cell 0: 4 trials, 3 goal-reached, 1 time-limit\n"));
  // Cell 2 has no trial: it is left out, and the header counts the cells stored.
  EXPECT_THAT(text, Not(HasSubstr("cell 2:")));
  EXPECT_THAT(text, HasSubstr("  2 cells (of a grid of 3) x 4 trials  seed 3  telos 9.9"));
  EXPECT_EQ(stored_cell_count(summarize(ResultsDatabase::open_existing(path_))), 2u);
}

TEST_F(SummaryOfADatabase, SelectsMetricsByNameAndPrefixInTheOrderGiven) {
  const auto summary = summarize(ResultsDatabase::open_existing(path_));
  const auto names = [](const CellSummary& c) {
    std::vector<std::string> n;
    for (const auto& m : c.metrics) n.push_back(m.name);
    return n;
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(names(select_metrics(summary, {"y", "x"}, "--metrics").cells[0]), (V{"y", "x"}));
  EXPECT_EQ(names(select_metrics(summary, {"y"}, "--metrics").cells[1]), (V{"y"}));
  EXPECT_EQ(names(select_metrics(summary, {"all"}, "--metrics").cells[2]), (V{"x", "y"}));
  EXPECT_EQ(names(select_metrics(summary, {"*", "x"}, "--metrics").cells[0]), (V{"x", "y"}));
  // The values travel with their metric.
  EXPECT_EQ(select_metrics(summary, {"y"}, "--metrics").cells[0].metrics[0].mean, 10.0);
  try {
    (void)select_metrics(summary, {"x", "z"}, "--metrics");
    ADD_FAILURE() << "an unknown metric was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--metrics: no metric 'z' in the database; expected 'all', a prefix ending in "
                 "'*' or one of: x, y");
  }
  // The default list skips what a database lacks.
  EXPECT_EQ(names(select_metrics(summary, {"z", "x"}, "--metrics", true).cells[0]), (V{"x"}));
  EXPECT_EQ(default_summary_metrics().size(), 11u);
}

TEST_F(SummaryOfADatabase, WritesCsv) {
  std::ostringstream out;
  write_summary_csv(out, summarize(ResultsDatabase::open_existing(path_)));
  EXPECT_EQ(out.str(),
            "cell,inference.beta,metric,n,mean,sd,ci95_low,ci95_high\n"
            "0,1,x,4,2.5,1.290994449,0.4457397432,4.554260257\n"
            "0,1,y,3,10,0,10,10\n"
            "1,20,x,1,5,,,\n"
            "1,20,y,0,,,,\n"
            "2,30,x,0,,,,\n"
            "2,30,y,0,,,,\n");
}

}  // namespace
}  // namespace telos::scenarios
