#pragma once

#include <optional>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/models/robot/joint_limits.hpp"
#include "telos/models/robot/mico_kinematics.hpp"
#include "telos/models/world/collision_world.hpp"

namespace telos::planners {

/// Options of the damped-least-squares inverse kinematics.
struct IkOptions {
  int random_seeds = 8;                     ///< random starting points besides the given start
  int max_iterations = 100;                 ///< DLS iterations per starting point
  double position_tolerance_m = 1e-3;       ///< accepted position error (m)
  double orientation_tolerance_rad = 0.01;  ///< accepted orientation error (rad)
  double damping = 0.01;                    ///< DLS damping λ
  double max_step_rad = 0.3;                ///< largest joint change per iteration (rad)
  double distinct_rad = 0.05;  ///< solutions closer than this (joint-space norm) are one
};

/// One IK solution.
struct IkSolution {
  Joints q = Joints::Zero();      ///< wrapped, within the joint limits
  double position_error_m = 0.0;  ///< |p(q) − p_goal| (m)
  double orientation_error_rad = 0.0;
  double distance_to_start = 0.0;  ///< joint-space norm of q − start (short way)
};

/// Every distinct collision-free solution found, nearest to the start first.
struct IkResult {
  std::vector<IkSolution> solutions;
  int seeds_tried = 0;
  int converged = 0;     ///< seeds that reached the tolerances (before collision filtering)
  int in_collision = 0;  ///< converged seeds rejected for collision
  [[nodiscard]] bool found() const { return !solutions.empty(); }
};

/// Inverse kinematics of the MICO to a 6-D pose: damped least squares from the start and from
/// `random_seeds` configurations drawn from the caller's stream. Immutable; thread-safe.
class InverseKinematics {
 public:
  explicit InverseKinematics(IkOptions options = {});

  [[nodiscard]] const IkOptions& options() const { return options_; }

  /// Every distinct solution for `goal` that `world` finds collision-free under `request` (or
  /// every solution when `world` is null), sorted by joint-space distance to `start`.
  /// @pre `goal` and `start` are finite (aborts otherwise: validate input before).
  [[nodiscard]] IkResult solve(const Pose& goal, const Joints& start, RandomStream& rng,
                               models::CollisionWorld* world = nullptr,
                               const models::CollisionRequest& request = {},
                               double gripper = 0.0) const;

  /// DLS iterations from `seed` toward `goal`; the converged configuration, or nothing.
  [[nodiscard]] std::optional<IkSolution> refine(const Pose& goal, const Joints& seed) const;

  /// Position (m) and orientation (rad) error of configuration `q` against `goal`.
  [[nodiscard]] std::pair<double, double> error(const Pose& goal, const Joints& q) const;

 private:
  IkOptions options_;
  models::MicoKinematics kinematics_;
  models::JointLimits limits_;
};

}  // namespace telos::planners
