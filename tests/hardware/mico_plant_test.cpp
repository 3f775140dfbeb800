#include "telos/hardware/mico_plant.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "telos/hardware/arm_driver.hpp"

namespace telos::hardware {
namespace {

constexpr JointArray kHome = {4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233};

TEST(MicoPlant, IntegratesJointVelocitiesLikeTheKinematicPlantAwayFromLimits) {
  const MicoPlant mico;
  const KinematicPlant simple;
  // 0.1 rad/s on j1 and −0.2 rad/s on j5 for one 10 ms tick: +0.001 and −0.002 rad.
  const JointArray qd = {0.1, 0, 0, 0, -0.2, 0};
  const PlantStep a = mico.step(kHome, 0.0, qd, 0.5, 0.01);
  const PlantStep b = simple.step(kHome, 0.0, qd, 0.5, 0.01);
  for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(a.q[j], b.q[j], 1e-12) << j;
  EXPECT_NEAR(a.q[0], kHome[0] + 0.001, 1e-12);
  EXPECT_NEAR(a.gripper, 0.005, 1e-12);
  EXPECT_FALSE(a.at_joint_limit);
}

TEST(MicoPlant, WrapsContinuousJointsAndStopsBoundedOnes) {
  const MicoPlant mico;
  JointArray q = kHome;
  q[0] = 2 * std::numbers::pi - 0.0005;  // j1 just below 2π, turning +0.1 rad/s for 10 ms
  q[1] = 50 * kDegree + 0.001;           // j2 just above its 50° limit, turning −0.5 rad/s
  const PlantStep s = mico.step(q, 0.0, {0.1, -0.5, 0, 0, 0, 0}, 0.0, 0.01);
  EXPECT_NEAR(s.q[0], 0.0005, 1e-9) << "wrapped into [0, 2π)";
  EXPECT_NEAR(s.q[1], 50 * kDegree, 1e-12);
  EXPECT_TRUE(s.at_joint_limit);
}

TEST(MicoPlant, ResolvesATwistThroughTheArmModel) {
  // 5 cm/s along x for 1 s from the home pose: the end effector moves ~5 cm along x.
  const MicoPlant mico;
  JointArray q = kHome;
  const auto& fk = mico.controller().kinematics();
  const Vec3 p0 = fk.end_effector(Eigen::Map<const Joints>(q.data())).translation();
  for (int i = 0; i < 100; ++i) {
    const auto qd = mico.resolve_twist(q, {0.05, 0, 0, 0, 0, 0}, 0.01);
    ASSERT_TRUE(qd.has_value());
    q = mico.step(q, 0.0, *qd, 0.0, 0.01).q;
  }
  const Vec3 p1 = fk.end_effector(Eigen::Map<const Joints>(q.data())).translation();
  EXPECT_NEAR(p1.x() - p0.x(), 0.05, 0.003);
  EXPECT_NEAR(p1.y() - p0.y(), 0.0, 0.003);
  EXPECT_NEAR(p1.z() - p0.z(), 0.0, 0.003);
}

TEST(MicoPlant, DriverExecutesCartesianCommandsWithIt) {
  const MicoPlant mico;
  ArmDriverOptions o;
  o.plant = &mico;
  ArmDriver d(o);
  CommandPacket p;
  p.sequence = 1;
  p.mode = CommandMode::kCartesian;
  p.velocity = {0, 0, 0.05, 0, 0, 0};
  d.receive(encode_command(p));
  d.step();
  EXPECT_EQ(d.status() & driver_status::kUnsupported, 0);
  bool moved = false;
  for (const double v : d.applied_velocity()) moved = moved || v != 0.0;
  EXPECT_TRUE(moved);
}

}  // namespace
}  // namespace telos::hardware
