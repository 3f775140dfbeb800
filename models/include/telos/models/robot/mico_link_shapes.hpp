#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "telos/core/eigen.hpp"
#include "telos/models/robot/mico_kinematics.hpp"

namespace telos::models {

/// The kind of a collision shape. Cylinders and capsules lie along their local z, centred.
enum class ShapeKind : std::uint8_t { kBox, kCylinder, kCapsule };

/// One rigid body of the arm's collision model.
struct LinkShape {
  std::string_view name;  ///< e.g. "upper_arm"
  ShapeKind kind = ShapeKind::kCapsule;
  double radius = 0.0;           ///< cylinder / capsule radius (m)
  double length = 0.0;           ///< cylinder height / capsule segment length (m)
  Vec3 box_size = Vec3::Zero();  ///< box full extents (m)
  int parent = -1;               ///< parent body in the kinematic tree (-1 for the base)
};

/// Number of arm bodies: base, shoulder, upper arm, forearm, two wrist links, hand, 2×2 finger
/// phalanges.
inline constexpr int kArmBodyCount = 11;

/// Poses of every arm body (the shape's local frame) in the base frame.
using ArmBodyPoses = std::array<Eigen::Isometry3d, kArmBodyCount>;

/// How fast each arm body can move, as lever arms: a point of body `i` moves at most
/// `Σ_j |q̇_j| joint[i][j] + |ċ| gripper[i]` (m/s) for joint rates q̇ (rad/s) and a gripper
/// closure rate ċ (1/s), in every configuration. So along any joint-space path a point of body
/// `i` travels at most `Σ_j |Δq_j| joint[i][j] + |Δc| gripper[i]`.
struct BodyMotionRadii {
  /// Per body, per joint: an upper bound (m) on the distance of any point of the body from the
  /// joint's axis; 0 for the joints the body does not follow.
  std::array<Joints, kArmBodyCount> joint;
  /// Per body: the most any of its points moves per unit of closure (m); 0 but for the fingers.
  std::array<double, kArmBodyCount> gripper{};
  /// Per body: the DH frame that carries it (0 base … 6 hand): joints 1 … frame move it.
  std::array<int, kArmBodyCount> frame{};
};

/// The MICO's collision shapes fitted to Kinova's meshes (see docs/robot.md) and where they sit
/// for a configuration. Immutable.
class MicoLinkShapes {
 public:
  static constexpr int kBase = 0;
  static constexpr int kShoulder = 1;
  static constexpr int kUpperArm = 2;
  static constexpr int kForearm = 3;
  static constexpr int kWrist1 = 4;
  static constexpr int kWrist2 = 5;
  static constexpr int kHand = 6;
  static constexpr int kFinger1Proximal = 7;
  static constexpr int kFinger1Distal = 8;
  static constexpr int kFinger2Proximal = 9;
  static constexpr int kFinger2Distal = 10;

  MicoLinkShapes();

  /// Every body's shape, indexed as the constants above.
  [[nodiscard]] const std::array<LinkShape, kArmBodyCount>& shapes() const { return shapes_; }

  /// Every body's pose for link frames `frames` and gripper closure `gripper` in [0, 1]
  /// (0 open, 1 closed; clamped). Allocation-free.
  void poses(const LinkFrames& frames, double gripper, ArmBodyPoses* out) const;
  /// The pose of body `body` alone, bit for bit `poses`' entry for it. @pre `body` in
  /// [0, kArmBodyCount).
  [[nodiscard]] Eigen::Isometry3d pose(const LinkFrames& frames, double gripper, int body) const;

  /// True when bodies `a` and `b` are never checked against each other for self-collision: they
  /// are at most two bodies apart in the kinematic tree (the 60° wrist's short links make
  /// neighbours-of-neighbours overlap in every configuration), or both are finger phalanges
  /// (closed fingers touch by design). @pre both in [0, kArmBodyCount).
  [[nodiscard]] bool adjacent(int a, int b) const;

  /// An upper bound (m) on how far any point of the arm moves per radian of each joint: the
  /// motion resolution of collision checks along a joint-space segment uses it.
  [[nodiscard]] static Joints sweep_radius();

  /// Lever arms of every body about every joint axis, derived from the DH table and the shapes
  /// (docs/robot.md, "How far a body can move"). Conservative by construction.
  [[nodiscard]] BodyMotionRadii motion_radii() const;

 private:
  std::array<LinkShape, kArmBodyCount> shapes_;
  std::array<Eigen::Isometry3d, kArmBodyCount> local_;  // pose in the parent DH frame
  std::array<int, kArmBodyCount> frame_;                // which DH frame carries the body
  std::array<std::array<bool, kArmBodyCount>, kArmBodyCount> adjacent_{};
};

}  // namespace telos::models
