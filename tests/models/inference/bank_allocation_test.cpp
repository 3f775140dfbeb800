// A step of all four estimators allocates no heap memory once the state is sized: this binary
// counts every global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "models/inference/synthetic_log.hpp"
#include "telos/models/inference/estimator_bank.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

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
  const long before = g_allocations.load();
  double sum = 0.0;
  for (const auto& in : inputs) {
    bank.step(in, &state);
    sum += state.confidence(EstimatorKind::kRbii2);
  }
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(sum, 0.0);
  EXPECT_TRUE(state.features.action_valid);
}

TEST(BankAllocation, TheCounterSeesAnAllocation) {
  const long before = g_allocations.load();
  auto* p = new int(3);
  const long after = g_allocations.load();
  delete p;
  EXPECT_EQ(after - before, 1);
}

}  // namespace
}  // namespace telos::models
