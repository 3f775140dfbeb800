#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"

namespace telos::models {

/// Where an operator should aim next along a reference.
struct ReferenceTarget {
  Pose pose;                ///< the reference pose `look_ahead_m` of arc length past `progress_m`
  double progress_m = 0.0;  ///< arc length (m) of the reference point closest to the end effector
  bool at_end = false;      ///< `pose` is the reference's final pose
};

/// What an operator needs from a reference motion to its goal: the end-effector path, queried by
/// arc length. The planners library adapts its `ReferenceTrajectory` to this; models/ provides
/// `StraightLineReference`. Implementations are immutable and safe to query from many threads.
class OperatorReference {
 public:
  virtual ~OperatorReference() = default;

  /// The end-effector path length (m); 0 for a reference that only rotates or stays.
  [[nodiscard]] virtual double length_m() const = 0;
  /// The final end-effector pose (the goal the reference was planned to).
  [[nodiscard]] virtual Pose final_pose() const = 0;
  /// The point of the path closest to `ee_position` at arc length >= `progress_hint_m` (so
  /// progress never goes backwards), and the pose `look_ahead_m` further along (clamped to the
  /// end). @pre `progress_hint_m` in [0, length_m()], `look_ahead_m >= 0`. Allocates nothing.
  [[nodiscard]] virtual ReferenceTarget look_ahead(const Vec3& ee_position, double progress_hint_m,
                                                   double look_ahead_m) const = 0;

  /// `progress_m / length_m()` in [0, 1] (1 for a zero-length reference).
  [[nodiscard]] double progress_fraction(double progress_m) const;
};

/// Outcome of a replanning request: an expected result, not an error.
enum class ReplanStatus : std::uint8_t {
  kOk,            ///< `reference` is set
  kNoPath,        ///< the planner found no path within its budget
  kInvalidStart,  ///< the current configuration is in collision or out of limits
  kInvalidGoal,   ///< the goal pose has no collision-free inverse kinematics solution
};

/// "ok", "no-path", "invalid-start", "invalid-goal".
[[nodiscard]] std::string_view replan_status_name(ReplanStatus status);

/// What the operator asks for when its intent changes (or at its first tick).
struct ReplanRequest {
  std::int64_t tick = 0;           ///< the tick of the request (for messages and caches)
  Joints joints = Joints::Zero();  ///< the arm's current joint configuration (rad)
  Pose ee_pose;                    ///< the current end-effector pose (base frame)
  std::size_t goal_index = 0;      ///< index of the new goal in the scenario's goal list
  Pose goal_pose;                  ///< the new goal's pose
};

/// A reference, or why there is none.
struct ReplanResult {
  ReplanStatus status = ReplanStatus::kNoPath;
  std::shared_ptr<const OperatorReference> reference;  ///< set exactly when `status == kOk`
  std::string message;                                 ///< detail for the trace when not ok
};

/// Plans a reference from the current configuration to a goal. `plan` is const and may be called
/// from many trials at once; implementations that plan with OMPL must keep that deterministic
/// (e.g. references planned before trials fan out and looked up here).
class ReferenceProvider {
 public:
  virtual ~ReferenceProvider() = default;
  [[nodiscard]] virtual ReplanResult plan(const ReplanRequest& request) const = 0;
};

}  // namespace telos::models
