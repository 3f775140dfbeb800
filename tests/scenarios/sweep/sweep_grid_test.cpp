#include "telos/scenarios/sweep_grid.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdlib>

#include "support/input_error_text.hpp"

namespace telos::scenarios {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

using telos::test::error_of;

TEST(SweepGrid, RangeOfElevenDeltas) {
  // 0:0.5:11: value i = (0 * (10 - i) + 0.5 i) / 10 = i / 20, written in shortest form.
  const auto axis = parse_grid_values("inference.delta", "0:0.5:11", "--delta");
  EXPECT_EQ(axis.key, "inference.delta");
  EXPECT_THAT(axis.values, ElementsAre("0", "0.05", "0.1", "0.15", "0.2", "0.25", "0.3", "0.35",
                                       "0.4", "0.45", "0.5"));
}

TEST(SweepGrid, RangeOfElevenBetasAndNegativeEnds) {
  EXPECT_THAT(parse_grid_values("inference.beta", "0:10:11", "--beta").values,
              ElementsAre("0", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10"));
  // -1:1:5: (-1 (4 - i) + i) / 4 = -1, -0.5, 0, 0.5, 1 (no "-0").
  EXPECT_THAT(parse_grid_values("k", "-1:1:5", "--grid").values,
              ElementsAre("-1", "-0.5", "0", "0.5", "1"));
  // Descending ranges are allowed: 3:1:3 gives 3, 2, 1.
  EXPECT_THAT(parse_grid_values("k", "3:1:3", "--grid").values, ElementsAre("3", "2", "1"));
  EXPECT_THAT(parse_grid_values("k", "2.5:2.5:1", "--grid").values, ElementsAre("2.5"));
}

TEST(SweepGrid, CommaListKeepsYamlTextTrimmed) {
  const auto axis = parse_grid_axis("assistance.estimator= none, rbii-1 ,rbii-2");
  EXPECT_EQ(axis.key, "assistance.estimator");
  EXPECT_THAT(axis.values, ElementsAre("none", "rbii-1", "rbii-2"));
  EXPECT_THAT(parse_grid_axis("trial.dt=0.01").values, ElementsAre("0.01"));
}

TEST(SweepGrid, BadSyntaxSaysWhatWasExpected) {
  EXPECT_EQ(error_of([] { (void)parse_grid_values("inference.delta", "0:1:0", "--delta"); }),
            "--delta: inference.delta: expected a whole number n >= 1 in a:b:n, got '0:1:0'");
  EXPECT_THAT(error_of([] { (void)parse_grid_axis("k=0:1"); }),
              HasSubstr("--grid: k: expected a range a:b:n (three fields), got '0:1'"));
  EXPECT_THAT(error_of([] { (void)parse_grid_axis("k=0:1:2:3"); }), HasSubstr("three fields"));
  EXPECT_THAT(error_of([] { (void)parse_grid_axis("k=a:1:3"); }),
              HasSubstr("expected finite numbers a and b"));
  EXPECT_THAT(error_of([] { (void)parse_grid_axis("k=0:inf:3"); }),
              HasSubstr("expected finite numbers a and b"));
  EXPECT_THAT(error_of([] { (void)parse_grid_axis("k=0:1:2.5"); }),
              HasSubstr("expected a whole number n >= 1"));
  EXPECT_THAT(error_of([] { (void)parse_grid_axis("k=0:1:-2"); }),
              HasSubstr("expected a whole number n >= 1"));
  EXPECT_THAT(error_of([] { (void)parse_grid_axis("k=0:1:1"); }), HasSubstr("a:b:1 needs a = b"));
  EXPECT_THAT(error_of([] { (void)parse_grid_axis("k=1,,2"); }),
              HasSubstr("k: expected a:b:n or a comma list"));
  EXPECT_THAT(error_of([] { (void)parse_grid_axis("k="); }), HasSubstr("comma list"));
  EXPECT_THAT(error_of([] { (void)parse_grid_axis("0:1:3"); }),
              HasSubstr("--grid: expected key.path=a:b:n"));
  EXPECT_THAT(error_of([] { (void)parse_grid_axis(" =1,2"); }), HasSubstr("expected key.path="));
}

TEST(SweepGrid, CellsAreRowMajorWithTheLastAxisFastest) {
  SweepGrid grid;
  EXPECT_EQ(grid.cell_count(), 1u);
  EXPECT_TRUE(grid.cell(0).empty());
  grid.add_axis(parse_grid_axis("inference.delta=0,0.5"));
  grid.add_axis(parse_grid_axis("inference.beta=1:3:3"));
  ASSERT_EQ(grid.cell_count(), 6u);
  // cell = 3 * delta_index + beta_index.
  EXPECT_THAT(grid.value_indices(0), ElementsAre(0u, 0u));
  EXPECT_THAT(grid.value_indices(2), ElementsAre(0u, 2u));
  EXPECT_THAT(grid.value_indices(3), ElementsAre(1u, 0u));
  EXPECT_THAT(grid.value_indices(5), ElementsAre(1u, 2u));
  const auto cell4 = grid.cell(4);
  ASSERT_EQ(cell4.size(), 2u);
  EXPECT_EQ(cell4[0].path, "inference.delta");
  EXPECT_EQ(cell4[0].value, "0.5");
  EXPECT_EQ(cell4[1].path, "inference.beta");
  EXPECT_EQ(cell4[1].value, "2");
}

TEST(SweepGrid, RefusesADuplicateKey) {
  SweepGrid grid;
  grid.add_axis(parse_grid_axis("inference.delta=0,0.5"), "--delta");
  EXPECT_EQ(error_of([&] { grid.add_axis(parse_grid_axis("inference.delta=1,2")); }),
            "--grid: inference.delta: this key is already swept");
}

TEST(SweepGrid, JsonRoundTrip) {
  SweepGrid grid;
  grid.add_axis(parse_grid_axis("a=1,2"));
  grid.add_axis(parse_grid_axis("b=x"));
  EXPECT_EQ(grid.to_json(), R"([{"key":"a","values":["1","2"]},{"key":"b","values":["x"]}])");
  EXPECT_EQ(SweepGrid::from_json(grid.to_json(), "db"), grid);
  EXPECT_THAT(error_of([] { (void)SweepGrid::from_json("{\"key\":1}", "db"); }),
              HasSubstr("db: grid: expected"));
  EXPECT_THAT(error_of([] { (void)SweepGrid::from_json("[{\"key\":1}]", "db"); }),
              HasSubstr("db: grid: expected"));
}

RC_GTEST_PROP(SweepGrid, RangesHitBothEndsExactlyAndAreMonotone, ()) {
  const double a = *rc::gen::inRange(-1000000, 1000000) / 1000.0;
  const double b = *rc::gen::inRange(-1000000, 1000000) / 1000.0;
  const auto n = static_cast<std::size_t>(*rc::gen::inRange(2, 60));
  const auto values = linspace_values(a, b, n);
  RC_ASSERT(values.size() == n);
  std::vector<double> x;
  for (const auto& v : values) x.push_back(std::strtod(v.c_str(), nullptr));
  RC_ASSERT(x.front() == a);
  RC_ASSERT(x.back() == b);
  for (std::size_t i = 1; i < n; ++i) {
    const bool monotone = a <= b ? x[i] >= x[i - 1] : x[i] <= x[i - 1];
    RC_ASSERT(monotone);
  }
}

}  // namespace
}  // namespace telos::scenarios
