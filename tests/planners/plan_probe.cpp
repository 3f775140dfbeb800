// Prints the bytes of one plan (tabletop scene, goal 0, seed 7) after `argv[1]` other plans, so
// a test can compare plans made in separate processes after different histories.
#include <cstdio>
#include <cstdlib>

#include "planners/plan_test_support.hpp"

int main(int argc, char** argv) {
  const int warmup = argc > 1 ? std::atoi(argv[1]) : 0;
  const auto model = telos::models::CollisionModel::make(telos::testing::tabletop_scene(4));
  const telos::planners::ReferencePlanner planner(model);
  for (int i = 0; i < warmup; ++i) {
    const auto r = planner.plan(telos::testing::goal_request(
        model->scene(), static_cast<std::size_t>(1 + i % 3), static_cast<std::uint64_t>(100 + i)));
    (void)r;
  }
  const auto result = planner.plan(telos::testing::goal_request(model->scene(), 0, 7));
  std::fputs(telos::testing::plan_bytes(result).c_str(), stdout);
  return 0;
}
