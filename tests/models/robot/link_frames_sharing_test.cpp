// The forward kinematics is computed once per configuration and handed on (the plant's link
// frames feed perception, the controller and the task check): these properties pin that every
// way of getting the end effector or the joint command from shared frames is the same
// arithmetic, bit for bit, as computing it from q.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "models/robot/arm_test_support.hpp"
#include "telos/models/robot/mico_kinematics.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"

namespace telos::models {
namespace {

// Bitwise equality of two doubles (distinguishes −0 from +0; a NaN equals only the same NaN).
bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

template <typename A, typename B>
bool same_bits(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      if (!same_bits(a(r, c), b(r, c))) return false;
    }
  }
  return true;
}

bool same_bits(const Pose& a, const Pose& b) {
  return same_bits(a.position, b.position) &&
         same_bits(a.orientation.coeffs(), b.orientation.coeffs());
}

// The end-effector frame as one running product T = T_1 T_2 … T_6 of the classic DH link
// transforms (docs/robot.md), each row written out entry by entry:
//   [cθ, −sθ cα, sθ sα, a cθ; sθ, cθ cα, −cθ sα, a sθ; 0, sα, cα, d; 0, 0, 0, 1].
Eigen::Isometry3d running_product(const MicoKinematics& k, const Joints& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    const DhRow& row = k.dh()[static_cast<std::size_t>(i)];
    const double ca = std::cos(row.alpha);
    const double sa = std::sin(row.alpha);
    const double theta = row.sign * q[i] + row.offset;
    const double ct = std::cos(theta);
    const double st = std::sin(theta);
    Eigen::Isometry3d link;
    link.matrix() << ct, -st * ca, st * sa, row.a * ct,  //
        st, ct * ca, -ct * sa, row.a * st,               //
        0.0, sa, ca, row.d,                              //
        0.0, 0.0, 0.0, 1.0;
    t = t * link;
  }
  return t;
}

// Configurations over the joint ranges, and some far outside them (unwrapped angles).
Joints any_configuration(RandomStream& rng) {
  Joints q = telos::testing::random_configuration(rng);
  if (rng.uniform(0.0, 1.0) < 0.25) {
    for (int i = 0; i < 6; ++i) q[i] += rng.uniform(-20.0, 20.0);
  }
  return q;
}

RC_GTEST_PROP(LinkFramesSharing, EndEffectorIsTheLastLinkFrameBitForBit, (std::uint64_t seed)) {
  RandomStream rng(seed);
  const Joints q = any_configuration(rng);
  const MicoKinematics k;
  const LinkFrames frames = k.link_frames(q);
  RC_ASSERT(same_bits(k.end_effector(q).matrix(), frames[6].matrix()));
  RC_ASSERT(same_bits(k.end_effector_pose(q), MicoKinematics::end_effector_pose(frames)));
  // The frames' pose is the last frame's origin and its rotation as a unit quaternion.
  const Pose pose = MicoKinematics::end_effector_pose(frames);
  RC_ASSERT(same_bits(pose.position, frames[6].translation()));
  RC_ASSERT(std::abs(pose.orientation.norm() - 1.0) < 1e-15);
  RC_ASSERT((pose.rotation() - frames[6].linear()).cwiseAbs().maxCoeff() < 1e-12);
}

RC_GTEST_PROP(LinkFramesSharing, LinkFramesChainIsTheRunningProductBitForBit,
              (std::uint64_t seed)) {
  // Accumulating the product in one frame (what the end effector was computed as before it
  // shared the link frames' code) and keeping every intermediate frame give the same bits: the
  // committed traces did not move when perception switched to the shared frames.
  RandomStream rng(seed);
  const Joints q = any_configuration(rng);
  const MicoKinematics k;
  RC_ASSERT(same_bits(running_product(k, q).matrix(), k.link_frames(q)[6].matrix()));
}

RC_GTEST_PROP(LinkFramesSharing, JacobianAndJointCommandFromSharedFramesBitForBit,
              (std::uint64_t seed)) {
  RandomStream rng(seed);
  const ResolvedRateController controller;
  ArmState state;
  state.q = telos::testing::random_configuration(rng);
  state.gripper = rng.uniform(0.0, 1.0);
  ArmCommand command;
  for (int i = 0; i < 6; ++i) command.twist[i] = rng.uniform(-0.3, 0.3);
  command.gripper_rate = rng.uniform(-1.0, 1.0);
  const LinkFrames frames = controller.kinematics().link_frames(state.q);
  RC_ASSERT(same_bits(controller.kinematics().jacobian(state.q),
                      controller.kinematics().jacobian(frames)));
  const JointCommand a = controller.command(state, command, 0.01, 7);
  const JointCommand b = controller.command(state, frames, command, 0.01, 7);
  RC_ASSERT(same_bits(a.qdot, b.qdot));
  RC_ASSERT(same_bits(a.gripper_rate, b.gripper_rate));
  RC_ASSERT(same_bits(a.damping, b.damping));
  RC_ASSERT(same_bits(a.scale, b.scale));
  RC_ASSERT(a.stopped_at_limit == b.stopped_at_limit);
}

TEST(LinkFramesSharing, ACommandReadsTheFramesItIsGiven) {
  // The overload uses the frames it is handed (it does not recompute them): frames of another
  // configuration give that configuration's Jacobian, hence another joint command.
  const ResolvedRateController controller;
  ArmState state;
  state.q = (Joints() << 4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233).finished();
  const ArmCommand command{(Twist() << 0.1, 0.0, 0.0, 0.0, 0.0, 0.0).finished(), 0.0};
  Joints other = state.q;
  other[0] += 0.5;
  const JointCommand own =
      controller.command(state, controller.kinematics().link_frames(state.q), command, 0.01);
  const JointCommand moved =
      controller.command(state, controller.kinematics().link_frames(other), command, 0.01);
  EXPECT_TRUE(same_bits(own.qdot, controller.command(state, command, 0.01).qdot));
  EXPECT_FALSE(same_bits(own.qdot, moved.qdot));
}

}  // namespace
}  // namespace telos::models
