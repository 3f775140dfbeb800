#include "telos/hardware/ros/kinova_units.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace telos::hardware::ros {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(KinovaUnits, JointVelocityIsDegreesPerSecond) {
  // 36°/s = 0.6283185 rad/s is the MICO's j1–j3 limit: the driver must read 36.
  const auto v = to_kinova_joint_velocity({36 * kPi / 180, -kPi / 4, 0, 48 * kPi / 180, 0, 1.0});
  EXPECT_FLOAT_EQ(v[0], 36.0F);
  EXPECT_FLOAT_EQ(v[1], -45.0F);
  EXPECT_FLOAT_EQ(v[2], 0.0F);
  EXPECT_FLOAT_EQ(v[3], 48.0F);
  EXPECT_FLOAT_EQ(v[5], static_cast<float>(180.0 / kPi));  // 1 rad/s = 57.2958°/s
  EXPECT_EQ(v[6], 0.0F);                                   // joint7: a 6-joint MICO
}

TEST(KinovaUnits, PoseVelocityKeepsSiUnits) {
  const auto v = to_kinova_pose_velocity({0.1, -0.2, 0.05, 0.5, 0, -0.25});
  EXPECT_FLOAT_EQ(v[0], 0.1F);
  EXPECT_FLOAT_EQ(v[1], -0.2F);
  EXPECT_FLOAT_EQ(v[3], 0.5F);
  EXPECT_FLOAT_EQ(v[5], -0.25F);
}

TEST(KinovaUnits, RobotNameDropsDriverSuffix) {
  EXPECT_EQ(robot_name("/m1n6s200_driver"), "m1n6s200");
  EXPECT_EQ(robot_name("m1n6s300_driver"), "m1n6s300");
  EXPECT_EQ(robot_name("/arm"), "arm");
}

TEST(KinovaUnits, FindsArmJointsByNameInAnyOrder) {
  // kinova-ros order: six arm joints, then finger joints; here shuffled.
  const std::vector<std::string_view> names = {
      "m1n6s200_joint_finger_1", "m1n6s200_joint_3", "m1n6s200_joint_1", "m1n6s200_joint_2",
      "m1n6s200_joint_6",        "m1n6s200_joint_5", "m1n6s200_joint_4", "m1n6s200_joint_finger_2"};
  std::string why;
  const auto order = find_arm_joints(names, &why);
  ASSERT_TRUE(order) << why;
  EXPECT_EQ(order->index, (std::array<int, 6>{2, 3, 1, 6, 5, 4}));
}

TEST(KinovaUnits, MissingOrDuplicateJointIsRejected) {
  std::string why;
  const std::vector<std::string_view> missing = {"a_joint_1", "a_joint_2", "a_joint_3", "a_joint_4",
                                                 "a_joint_5"};
  EXPECT_FALSE(find_arm_joints(missing, &why));
  EXPECT_EQ(why, "no joint named '*joint_6'");
  const std::vector<std::string_view> twice = {"a_joint_1", "b_joint_1"};
  EXPECT_FALSE(find_arm_joints(twice, &why));
  EXPECT_EQ(why, "joint 1 named twice");
  // No names at all: positions 0..5.
  const auto plain = find_arm_joints({}, &why);
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->index, (std::array<int, 6>{0, 1, 2, 3, 4, 5}));
}

TEST(KinovaUnits, ContinuousJointsWrapBoundedJointsDoNot) {
  // The driver reports Kinova's actuator angles in rad; continuous joints may have turned more
  // than once: -90° reads as 270°, 370° as 10°. j2/j3 are bounded and passed through.
  const JointOrder order{{0, 1, 2, 3, 4, 5}};
  const std::vector<double> positions = {-kPi / 2, 2.92482, 1.002, 370 * kPi / 180, 2 * kPi, 1.0};
  const auto q = joint_angles_from_driver(positions, order);
  ASSERT_TRUE(q);
  EXPECT_NEAR((*q)[0], 3 * kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ((*q)[1], 2.92482);
  EXPECT_DOUBLE_EQ((*q)[2], 1.002);
  EXPECT_NEAR((*q)[3], 10 * kPi / 180, 1e-12);
  EXPECT_NEAR((*q)[4], 0.0, 1e-12);
  const std::vector<double> bad = {0, std::nan(""), 0, 0, 0, 0};
  EXPECT_FALSE(joint_angles_from_driver(bad, order));
  const std::vector<double> short_msg = {0, 1, 2};
  EXPECT_FALSE(joint_angles_from_driver(short_msg, order));
}

TEST(KinovaUnits, GripperFromFingerCounts) {
  EXPECT_DOUBLE_EQ(*gripper_from_fingers(0, 0, 6800), 0.0);
  EXPECT_DOUBLE_EQ(*gripper_from_fingers(3400, 6800, 6800), 0.75);  // mean 5100 / 6800
  EXPECT_DOUBLE_EQ(*gripper_from_fingers(7000, 7000, 6800), 1.0);   // clamped
  EXPECT_FALSE(gripper_from_fingers(std::nan(""), 0, 6800));
}

TEST(KinovaUnits, PredictionIntegratesAndRespectsLimits) {
  const ArmLimits limits;
  // j1 at 6.2 rad + 0.5 rad/s × 0.2 s = 6.3 → wraps to 6.3 − 2π; j2 at 310° − 0.01 rad pushed
  // up by 0.2 rad stops at 310°; j3 moves freely by −0.1 × 0.2 = −0.02.
  const auto q = predict_joints({6.2, 310 * kPi / 180 - 0.01, 1.0, 0, 0, 0},
                                {0.5, 1.0, -0.1, 0, 0, 0}, 0.2, limits);
  EXPECT_NEAR(q[0], 6.3 - 2 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(q[1], 310 * kPi / 180);
  EXPECT_NEAR(q[2], 0.98, 1e-12);
}

RC_GTEST_PROP(KinovaUnits, PredictedAnglesStayInRange, (double a, double b, double v, double w)) {
  const ArmLimits limits;
  const double q2 = 50 * kPi / 180 + std::fmod(std::fabs(a), 260 * kPi / 180);
  const double q1 = std::fmod(std::fabs(b), 2 * kPi);
  const double qd1 = std::fmod(v, 1.0);
  const double qd2 = std::fmod(w, 1.0);
  RC_PRE(std::isfinite(q1) && std::isfinite(q2) && std::isfinite(qd1) && std::isfinite(qd2));
  const auto q = predict_joints({q1, q2, 1.0, 0, 0, 0}, {qd1, qd2, 0, 0, 0, 0}, 0.01, limits);
  RC_ASSERT(q[0] >= 0.0);
  RC_ASSERT(q[0] < 2 * kPi);
  RC_ASSERT(q[1] >= limits.lower(1));
  RC_ASSERT(q[1] <= limits.upper(1));
}

}  // namespace
}  // namespace telos::hardware::ros
