#include "telos/planners/plan_cache.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "planners/plan_test_support.hpp"
#include "telos/core/input_error.hpp"

namespace telos::planners {
namespace {

using telos::testing::goal_request;

TEST(PlanCache, PlansOncePerKey) {
  const ReferencePlanner planner(models::CollisionModel::make(telos::testing::tabletop_scene(4)));
  PlanCache cache;
  const auto& scene = planner.model().scene();
  const auto a = cache.get(planner, goal_request(scene, 0, 7));
  const auto b = cache.get(planner, goal_request(scene, 0, 7));
  EXPECT_EQ(a, b);
  EXPECT_EQ(cache.plans_computed(), 1U);
  const auto c = cache.get(planner, goal_request(scene, 0, 8));  // another seed
  EXPECT_NE(a, c);
  PlanRequest moved = goal_request(scene, 0, 7);
  moved.start.q[0] += 1e-6;  // another start
  EXPECT_NE(PlanCache::key(planner, moved), PlanCache::key(planner, goal_request(scene, 0, 7)));
  EXPECT_EQ(cache.plans_computed(), 2U);
  EXPECT_EQ(cache.find(PlanCache::key(planner, goal_request(scene, 0, 7))), a);
  EXPECT_EQ(cache.find(PlanCache::key(planner, moved)), nullptr);
}

TEST(PlanCache, KeysSeeTheSceneContent) {
  const ReferencePlanner four(models::CollisionModel::make(telos::testing::tabletop_scene(4)));
  const ReferencePlanner three(models::CollisionModel::make(telos::testing::tabletop_scene(3)));
  const PlanRequest r = goal_request(four.model().scene(), 0, 7);
  EXPECT_NE(PlanCache::key(four, r), PlanCache::key(three, r));
  EXPECT_EQ(PlanCache::key(four, r).request, PlanCache::key(three, r).request);
}

TEST(PlanCache, ConcurrentAskersShareOnePlan) {
  const ReferencePlanner planner(models::CollisionModel::make(telos::testing::tabletop_scene(4)));
  PlanCache cache;
  std::vector<std::shared_ptr<const PlanResult>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i) {
    threads.emplace_back(
        [&, i] { got[i] = cache.get(planner, goal_request(planner.model().scene(), 1, 3)); });
  }
  for (auto& t : threads) t.join();
  for (const auto& r : got) EXPECT_EQ(r, got[0]);
  EXPECT_EQ(cache.plans_computed(), 1U);
  EXPECT_EQ(got[0]->status, PlanStatus::kExact);
}

TEST(PlanCache, AFailedPlanIsNotCached) {
  const ReferencePlanner planner(models::CollisionModel::make(telos::testing::tabletop_scene(4)));
  PlanCache cache;
  PlanRequest bad = goal_request(planner.model().scene(), 0, 1);
  bad.planner = "nope";
  EXPECT_THROW((void)cache.get(planner, bad), InputError);
  EXPECT_EQ(cache.size(), 0U);
}

}  // namespace
}  // namespace telos::planners
