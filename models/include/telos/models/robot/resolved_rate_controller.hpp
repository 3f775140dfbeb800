#pragma once

#include <cstdint>
#include <optional>

#include "telos/core/eigen.hpp"
#include "telos/models/robot/joint_limits.hpp"
#include "telos/models/robot/mico_kinematics.hpp"

namespace telos::models {

/// The arm's mutable state: joint angles and gripper closure. A plain value; copy it freely.
struct ArmState {
  Joints q = Joints::Zero();  ///< actuator angles (rad); continuous joints in [0, 2π)
  double gripper = 0.0;       ///< closure in [0, 1]: 0 open, 1 closed
};

/// What the arm is told for one tick: an end-effector twist and a gripper rate.
struct ArmCommand {
  Twist twist = Twist::Zero();  ///< `[v; w]` in the base frame (m/s, rad/s)
  double gripper_rate = 0.0;    ///< closure per second, positive closes
};

/// Joint velocities for one tick, after every limit, with what the limits did.
struct JointCommand {
  Joints qdot = Joints::Zero();   ///< rad/s, held for the tick
  double gripper_rate = 0.0;      ///< closure per second, within the finger speed
  double damping = 0.0;           ///< λ of the damped least squares (0 away from singularities)
  double scale = 1.0;             ///< factor applied to keep speed limits (1: none was hit)
  /// A bounded joint was stopped at its position limit, or (`command`) locked within one tick
  /// of it: either way a limit changed the twist.
  bool stopped_at_limit = false;
};

/// Options of `ResolvedRateController`. Defaults are the MICO's (docs/robot.md).
struct ResolvedRateOptions {
  JointLimits limits;
  /// Largest end-effector linear speed (m/s).
  double max_linear_speed = 0.2;
  /// Damping at a singularity (λ_max). The damping grows as λ² = λ_max² (1 − w/w₀)² when the
  /// manipulability w = |det J| falls below `manipulability_threshold` (w₀), and is 0 above it.
  double max_damping = 0.05;
  /// w₀ (m³: three linear rows of J carry metres). Over random joint configurations the median w is
  /// 4e-3, the Kinova home pose 3e-3.
  double manipulability_threshold = 1e-3;
};

/// Resolved-rate control of the MICO: a commanded twist becomes joint velocities by damped least
/// squares, then the speed limits scale the whole command (direction kept) and the bounded joints
/// stop at their position limits. Immutable; safe to share across threads; allocation-free.
class ResolvedRateController {
 public:
  /// @pre options are positive and finite (checked: throws `telos::InputError`).
  explicit ResolvedRateController(ResolvedRateOptions options = {});

  [[nodiscard]] const ResolvedRateOptions& options() const { return options_; }
  [[nodiscard]] const MicoKinematics& kinematics() const { return kinematics_; }

  /// Joint velocities that realise `command` from `state` for one tick of `dt_s` seconds.
  /// Throws `telos::InputError` (naming `tick` when given) if the command is NaN or infinite.
  /// @pre `state` is finite and within limits, `dt_s > 0` (aborts otherwise).
  [[nodiscard]] JointCommand command(const ArmState& state, const ArmCommand& command, double dt_s,
                                     std::optional<std::int64_t> tick = std::nullopt) const;
  /// `command(state, command, dt_s, tick)` with the link frames of `state.q` already computed
  /// (`MicoKinematics::link_frames`), for a caller that has them: the same result bit for bit.
  /// @pre `frames` are the link frames of `state.q` (not checked).
  [[nodiscard]] JointCommand command(const ArmState& state, const LinkFrames& frames,
                                     const ArmCommand& command, double dt_s,
                                     std::optional<std::int64_t> tick = std::nullopt) const;

  /// Whether the pivots `D` of the LDLT factorisation of J Jᵀ (undamped) show the manipulability
  /// |det J| at least `w0` (m³) beyond doubt: then the LU determinant `command` would otherwise ask
  /// for is at least `w0` too, so the damping is 0. False says nothing (the caller asks the LU).
  /// Their product is (det J)²; it must reach max(4 w0², 1e-8).
  [[nodiscard]] static bool pivots_show_manipulability(const Joints& pivots, double w0);

  /// Applies the joint limits to raw joint velocities (rad/s) and a gripper rate, as `command`
  /// does after its solve: for callers that command joints directly (a fake arm driver).
  /// Throws `telos::InputError` (naming `tick`) on NaN or infinite input.
  [[nodiscard]] JointCommand limit(const ArmState& state, const Joints& qdot, double gripper_rate,
                                   double dt_s,
                                   std::optional<std::int64_t> tick = std::nullopt) const;

  /// The state after holding `command` for `dt_s` seconds: joints integrated (continuous joints
  /// wrapped into [0, 2π), bounded joints clamped to their limits) and the gripper in [0, 1].
  [[nodiscard]] ArmState integrate(const ArmState& state, const JointCommand& command,
                                   double dt_s) const;

  /// `integrate(state, command(state, arm_command, dt_s, tick), dt_s)`.
  [[nodiscard]] ArmState step(const ArmState& state, const ArmCommand& arm_command, double dt_s,
                              std::optional<std::int64_t> tick = std::nullopt) const;

 private:
  JointCommand finish(const ArmState& state, const Joints& direction, double max_scale,
                      double gripper_rate, double dt_s) const;

  ResolvedRateOptions options_;
  MicoKinematics kinematics_;
};

}  // namespace telos::models
