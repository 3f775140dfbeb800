#include "telos/scenarios/sweep_spec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "telos/core/random_stream.hpp"

namespace telos::scenarios {
namespace {

SweepSpec example_spec() {
  SweepSpec spec;
  spec.scenario_hash = "abc123";
  spec.grid.add_axis(parse_grid_axis("inference.delta=0:0.5:3"));
  spec.trials = 5;
  spec.seed = 42;
  return spec;
}

TEST(SweepSpec, TrialSeedsDependOnlyOnSeedCellAndTrial) {
  // The seeds of a 20 x 30 block, computed in forward order, then in a shuffled order on a
  // fresh pass: the same numbers, so neither run order nor thread can enter a seed.
  std::vector<std::pair<std::size_t, std::size_t>> keys;
  for (std::size_t c = 0; c < 20; ++c) {
    for (std::size_t t = 0; t < 30; ++t) keys.emplace_back(c, t);
  }
  std::vector<std::uint64_t> forward;
  for (const auto& [c, t] : keys) forward.push_back(trial_seed(7, c, t));
  auto shuffled = keys;
  RandomStream rng(99);
  for (std::size_t i = shuffled.size(); i > 1; --i)
    std::swap(shuffled[i - 1], shuffled[rng.below(i)]);
  for (const auto& [c, t] : shuffled) EXPECT_EQ(trial_seed(7, c, t), forward[c * 30 + t]);
  // Distinct, 63-bit, and changed by every input.
  EXPECT_EQ(std::set<std::uint64_t>(forward.begin(), forward.end()).size(), forward.size());
  for (const auto s : forward) EXPECT_LT(s, std::uint64_t{1} << 63);
  EXPECT_NE(trial_seed(7, 1, 2), trial_seed(8, 1, 2));
  EXPECT_NE(trial_seed(7, 1, 2), trial_seed(7, 2, 1));
  // Golden: pinned so that a change to the derivation (which would silently change every stored
  // sweep's meaning) fails here.
  EXPECT_EQ(trial_seed(1, 0, 0), 0x55d2f5504d7fde21ULL);
  EXPECT_EQ(trial_seed(42, 3, 17), 0x102e881e683349d5ULL);
}

TEST(SweepSpec, IdChangesWithEachInputAndNothingElse) {
  const auto base = example_spec();
  const std::string id = base.id();
  EXPECT_EQ(id, "9ebfd95fd6aff379");  // pinned: stored databases must stay resumable
  EXPECT_EQ(example_spec().id(), id);
  auto other = base;
  other.scenario_hash = "abc124";
  EXPECT_NE(other.id(), id);
  other = base;
  other.trials = 6;
  EXPECT_NE(other.id(), id);
  other = base;
  other.seed = 43;
  EXPECT_NE(other.id(), id);
  other = base;
  other.grid = SweepGrid{};
  other.grid.add_axis(parse_grid_axis("inference.delta=0:0.5:4"));
  EXPECT_NE(other.id(), id);
  // The same values given as a list are the same grid, so the same sweep.
  other = base;
  other.grid = SweepGrid{};
  other.grid.add_axis(parse_grid_axis("inference.delta=0,0.25,0.5"));
  EXPECT_EQ(other.id(), id);
}

}  // namespace
}  // namespace telos::scenarios
