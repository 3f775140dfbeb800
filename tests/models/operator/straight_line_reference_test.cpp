// The straight-line reference and the pose error helpers.
#include "telos/models/operator/straight_line_reference.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>

#include "telos/models/assist/potential_field.hpp"
#include "telos/models/operator/task_tolerance.hpp"

namespace telos::models {
namespace {

Pose make_pose(Vec3 p, double yaw) {
  Pose out;
  out.position = p;
  out.orientation = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  return out;
}

TEST(StraightLineReference, LooksAheadAlongTheSegment) {
  // From (0,0,0) to (0.4,0,0), yaw 0 → 0.8 rad: length 0.4 m.
  const StraightLineReference ref(make_pose(Vec3::Zero(), 0.0), make_pose(Vec3(0.4, 0, 0), 0.8));
  EXPECT_DOUBLE_EQ(ref.length_m(), 0.4);
  // At (0.1, 0.05, 0): closest arc length 0.1; 0.1 m ahead is s = 0.2, halfway: yaw 0.4.
  const auto t = ref.look_ahead(Vec3(0.1, 0.05, 0), 0.0, 0.1);
  EXPECT_NEAR(t.progress_m, 0.1, 1e-12);
  EXPECT_NEAR((t.pose.position - Vec3(0.2, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(rotation_error(Quat::Identity(), t.pose.orientation).z(), 0.4, 1e-12);
  EXPECT_FALSE(t.at_end);
  EXPECT_NEAR(ref.progress_fraction(t.progress_m), 0.25, 1e-12);
  // Progress never goes backwards: a hint of 0.3 wins over the projection 0.1.
  EXPECT_NEAR(ref.look_ahead(Vec3(0.1, 0, 0), 0.3, 0.05).progress_m, 0.3, 1e-12);
  // Near the end the target is the final pose.
  const auto end = ref.look_ahead(Vec3(0.38, 0, 0), 0.0, 0.1);
  EXPECT_TRUE(end.at_end);
  EXPECT_EQ(end.pose.position, Vec3(0.4, 0, 0));
}

TEST(StraightLineReference, ZeroLengthReferenceIsItsFinalPose) {
  const StraightLineReference ref(make_pose(Vec3(1, 2, 3), 0.0), make_pose(Vec3(1, 2, 3), 1.0));
  EXPECT_EQ(ref.length_m(), 0.0);
  const auto t = ref.look_ahead(Vec3(0, 0, 0), 0.0, 0.1);
  EXPECT_TRUE(t.at_end);
  EXPECT_EQ(ref.progress_fraction(0.0), 1.0);
}

TEST(StraightLineProvider, PlansFromTheCurrentPoseToTheGoal) {
  const StraightLineProvider provider;
  ReplanRequest r;
  r.ee_pose = make_pose(Vec3(0.1, 0.1, 0.1), 0.0);
  r.goal_pose = make_pose(Vec3(0.1, 0.4, 0.5), 0.2);
  const auto result = provider.plan(r);
  ASSERT_EQ(result.status, ReplanStatus::kOk);
  ASSERT_NE(result.reference, nullptr);
  EXPECT_DOUBLE_EQ(result.reference->length_m(), 0.5);  // a 3-4-5 triangle: 0.3, 0.4 → 0.5
  EXPECT_EQ(result.reference->final_pose().position, r.goal_pose.position);
}

TEST(TaskTolerance, TaskCompleteNeedsClosedGripperAndBothTolerances) {
  const Pose goal = make_pose(Vec3(0.3, 0.0, 0.2), 0.0);
  EXPECT_TRUE(task_complete(make_pose(Vec3(0.3, 0.019, 0.2), 0.099), goal, 1.0));
  EXPECT_FALSE(task_complete(make_pose(Vec3(0.3, 0.021, 0.2), 0.0), goal, 1.0));
  EXPECT_FALSE(task_complete(make_pose(Vec3(0.3, 0.0, 0.2), 0.101), goal, 1.0));
  EXPECT_TRUE(task_complete(goal, goal, 0.95));  // closed around an object: 95 %
  EXPECT_FALSE(task_complete(goal, goal, 0.9499));
}

// Progress is monotone and the target is never behind the closest point.
RC_GTEST_PROP(StraightLineReference, ProgressIsMonotoneAndTargetAhead, ()) {
  const StraightLineReference ref(make_pose(Vec3::Zero(), 0.0), make_pose(Vec3(0.3, 0.2, -0.1), 1));
  double hint = 0.0;
  const auto n = *rc::gen::inRange(1, 30);
  for (int i = 0; i < n; ++i) {
    const Vec3 p(*rc::gen::inRange(-100, 400) / 1000.0, *rc::gen::inRange(-100, 300) / 1000.0,
                 *rc::gen::inRange(-200, 100) / 1000.0);
    const auto t = ref.look_ahead(p, hint, 0.05);
    RC_ASSERT(t.progress_m >= hint);
    RC_ASSERT(t.progress_m <= ref.length_m());
    RC_ASSERT(
        (t.pose.position - ref.pose_at(std::min(ref.length_m(), t.progress_m + 0.05)).position)
            .norm() < 1e-12);
    hint = t.progress_m;
  }
}

}  // namespace
}  // namespace telos::models
