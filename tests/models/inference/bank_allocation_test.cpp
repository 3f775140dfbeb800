// A step of all five estimators allocates no heap memory once the state is sized: this binary
// counts every global operator new.
#include <gtest/gtest.h>

#include <cstdlib>

#include "models/inference/synthetic_log.hpp"
#include "support/counting_new.hpp"
#include "telos/models/inference/estimator_bank.hpp"

namespace telos::models {
namespace {

TEST(BankAllocation, AStepOfAllFourEstimatorsAllocatesNothing) {
  std::vector<Goal> goals(16);
  RandomStream rng(1);
  for (std::size_t g = 0; g < goals.size(); ++g) {
    goals[g].name = "g" + std::to_string(g);
    goals[g].pose.position = Vec3(rng.uniform(0, 0.6), rng.uniform(-0.4, 0.4), rng.uniform(0, 0.4));
  }
  testing::SyntheticOptions o;
  o.steps = 300;  // 30 s at 10 Hz: the 2 s window fills and slides many times
  o.beta_true = 2.0;
  o.change_step = 150;
  o.second_goal = 5;
  const auto rows = testing::synthetic_log(goals, o, rng);
  std::vector<InferenceInput> inputs;
  for (const auto& r : rows) inputs.push_back(testing::input_of(r, goals));
  const EstimatorBank bank(InferenceConfig{});
  BankState state = bank.make_state(goals.size());
  const long before = telos::test::allocation_count();
  double sum = 0.0;
  for (const auto& in : inputs) {
    bank.step(in, &state);
    sum += state.confidence(EstimatorKind::kRbii2);
  }
  const long after = telos::test::allocation_count();
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(sum, 0.0);
  EXPECT_TRUE(state.features.action_valid);
}

}  // namespace
}  // namespace telos::models
