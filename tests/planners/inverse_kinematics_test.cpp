#include "telos/planners/inverse_kinematics.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "models/robot/arm_test_support.hpp"
#include "planners/plan_test_support.hpp"

namespace telos::planners {
namespace {

TEST(InverseKinematics, StartThatSolvesComesFirstAtZeroDistance) {
  const InverseKinematics ik;
  const Joints q = testing::home_configuration();
  const Pose goal = models::MicoKinematics().end_effector_pose(q);
  RandomStream rng(1);
  const IkResult r = ik.solve(goal, q, rng);
  ASSERT_TRUE(r.found());
  EXPECT_LT(r.solutions[0].distance_to_start, 1e-6);
  EXPECT_LE(r.solutions[0].position_error_m, 1e-3);
  // Solutions are distinct and sorted by distance to the start.
  for (std::size_t i = 1; i < r.solutions.size(); ++i) {
    EXPECT_GE(r.solutions[i].distance_to_start, r.solutions[i - 1].distance_to_start);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE(models::joint_difference(r.solutions[i].q, r.solutions[j].q).norm(),
                ik.options().distinct_rad);
    }
  }
}

TEST(InverseKinematics, OutOfReachHasNoSolution) {
  // 1.5 m from the base: twice the arm's reach.
  const InverseKinematics ik;
  Pose goal;
  goal.position = Vec3(1.5, 0.0, 0.3);
  RandomStream rng(2);
  const IkResult r = ik.solve(goal, testing::home_configuration(), rng);
  EXPECT_FALSE(r.found());
  EXPECT_EQ(r.seeds_tried, ik.options().random_seeds + 1);
}

TEST(InverseKinematics, CollidingSolutionsAreDropped) {
  // A box around the end effector's pose at home: every solution puts the hand in it.
  const Joints q = testing::home_configuration();
  const Pose goal = models::MicoKinematics().end_effector_pose(q);
  models::CollisionWorld world(models::Scene(
      std::nullopt, {testing::make_box("wall", Vec3(0.3, 0.3, 0.3), goal.position)}, {}, "wall"));
  const InverseKinematics ik;
  RandomStream rng(3);
  const IkResult r = ik.solve(goal, q, rng, &world);
  EXPECT_FALSE(r.found());
  EXPECT_GE(r.in_collision, 1);
}

RC_GTEST_PROP(InverseKinematics, FindsASolutionForAnyReachablePose, (std::uint64_t seed)) {
  static models::CollisionWorld world(models::Scene{});
  RandomStream rng(seed);
  const Joints q = telos::testing::random_configuration(rng);
  RC_PRE(!world.collide(models::ArmState{q, 0.0}).in_collision);
  const Pose goal = models::MicoKinematics().end_effector_pose(q);
  // Random restarts find every reachable pose only with enough of them: poses near the j2/j3
  // limits or a wrist singularity have small basins (8 restarts of 100 iterations missed one).
  IkOptions options;
  options.random_seeds = 32;
  options.max_iterations = 200;
  const InverseKinematics ik(options);
  RandomStream ik_rng = rng.split("ik");
  const IkResult r = ik.solve(goal, telos::testing::random_configuration(rng), ik_rng, &world);
  RC_ASSERT(r.found());
  for (const IkSolution& s : r.solutions) {
    const auto [ep, er] = ik.error(goal, s.q);
    RC_ASSERT(ep <= 1e-3);
    RC_ASSERT(er <= 0.01);
    RC_ASSERT(models::JointLimits().within(s.q));
  }
}

}  // namespace
}  // namespace telos::planners
