#pragma once

#include <array>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"

namespace telos::models {

/// One row of a classic Denavit–Hartenberg table, `θ = sign * q + offset`.
struct DhRow {
  double a = 0.0;       ///< link length along x_i (m)
  double alpha = 0.0;   ///< link twist about x_i (rad)
  double d = 0.0;       ///< link offset along z_{i-1} (m)
  double sign = 1.0;    ///< ±1: actuator direction
  double offset = 0.0;  ///< θ at q = 0 (rad)
};

/// The pose of every DH frame in the base frame: `[0]` is the base (identity), `[i]` the frame
/// after joint i, `[6]` the end effector (between the fingertips, z along the approach axis).
using LinkFrames = std::array<Eigen::Isometry3d, 7>;

/// A 6×6 geometric Jacobian in the base frame: rows `[v; w]`, columns the joints (per rad).
using Jacobian = Eigen::Matrix<double, 6, 6>;

/// Kinova MICO 6-DoF kinematics from the classic DH table of docs/robot.md (60° wrist), on the
/// physical actuator angles `q` the Kinova driver reports. Immutable; safe to share across threads.
class MicoKinematics {
 public:
  static constexpr double kD1 = 0.2755;  ///< base to shoulder (m)
  static constexpr double kD2 = 0.29;    ///< upper arm (m)
  static constexpr double kD3 = 0.1233;  ///< forearm (m)
  static constexpr double kD4 = 0.0741;  ///< first wrist link (m)
  static constexpr double kD5 = 0.0741;  ///< second wrist link (m)
  static constexpr double kD6 = 0.160;   ///< wrist to end effector (m)
  static constexpr double kE2 = 0.0070;  ///< elbow offset (m)
  /// sin(aa) / sin(2 aa) for the 60° wrist (aa = 30°).
  static constexpr double kWristK = 0.57735026918962573;

  MicoKinematics();

  /// The DH table, joint 1 first.
  [[nodiscard]] const std::array<DhRow, 6>& dh() const { return dh_; }

  /// Every link frame for configuration `q` (rad), written to `frames`. Allocation-free.
  void link_frames(const Joints& q, LinkFrames* frames) const;
  /// Every link frame for configuration `q` (rad).
  [[nodiscard]] LinkFrames link_frames(const Joints& q) const;
  /// The end-effector frame for `q` (rad), in the base frame: `link_frames(q)[6]`, the same
  /// arithmetic bit for bit.
  [[nodiscard]] Eigen::Isometry3d end_effector(const Joints& q) const;
  /// The end-effector pose for `q` (rad), in the base frame: `end_effector_pose(link_frames(q))`.
  [[nodiscard]] Pose end_effector_pose(const Joints& q) const;
  /// The end-effector pose of link frames already computed (`frames[6]`: its origin, and its
  /// rotation as a normalised quaternion), bit for bit what `end_effector_pose(q)` gives for the
  /// `q` the frames were computed at.
  [[nodiscard]] static Pose end_effector_pose(const LinkFrames& frames);

  /// The geometric Jacobian (twist `[v; w]` of the end effector per joint rate) from link frames.
  [[nodiscard]] Jacobian jacobian(const LinkFrames& frames) const;
  /// The geometric Jacobian at `q` (rad).
  [[nodiscard]] Jacobian jacobian(const Joints& q) const;

  /// `a * b` for two isometries, the same floating-point operations in the same order as Eigen's
  /// product (rows 0 and 1 summed left to right, row 2 as a0 + (a1 + a2), then the translation),
  /// so the same bits, written out for the forward kinematics' six products per configuration.
  static void compose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                      Eigen::Isometry3d* out);

  /// The shoulder point (origin of frame 1, on joint 2's axis) in the base frame (m).
  [[nodiscard]] static Vec3 shoulder() { return {0.0, 0.0, kD1}; }

 private:
  std::array<DhRow, 6> dh_;
  std::array<double, 6> cos_alpha_{};  // cos α and sin α per row, computed once
  std::array<double, 6> sin_alpha_{};
};

}  // namespace telos::models
