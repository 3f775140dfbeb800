#pragma once

#include <memory>

#include "telos/models/world/collision_world.hpp"
#include "telos/planners/inverse_kinematics.hpp"
#include "telos/planners/plan_request.hpp"

namespace telos::planners {

/// Plans collision-free reference trajectories for the MICO in one scene with OMPL: IK to the
/// approach (pre-grasp) pose, a joint-space plan to it, simplification, the straight Cartesian
/// approach to the grasp pose, and timing within the joint speed limits.
///
/// Search space: a compound of SO(2) for j1, j4, j5, j6 and bounded reals for j2, j3. A state
/// is valid when the arm (at the start's gripper closure) is collision-free against the scene
/// and itself; motions are checked so that no arm point moves more than
/// `PlanRequest::motion_resolution_m` between checks.
///
/// Determinism: a plan is a pure function of (scene, request). OMPL's process-wide seed is not
/// relied on: every random number that can reach the path comes from a telos stream derived
/// from `request.seed` (the state samplers) or from OMPL generators reseeded locally from it
/// (the planner's and the simplifier's), so plans repeat bit for bit whatever ran before them
/// and on whichever thread. Immutable; `plan` may run concurrently on many threads.
///
/// The joint-space search runs in the planner module (`planner_module.hpp`), loaded by the first
/// plan that needs a search; `plan` throws `telos::InputError` when no module can be loaded.
class ReferencePlanner {
 public:
  /// @pre `model` is not null.
  explicit ReferencePlanner(std::shared_ptr<const models::CollisionModel> model);

  [[nodiscard]] const models::CollisionModel& model() const { return *model_; }
  [[nodiscard]] const std::shared_ptr<const models::CollisionModel>& shared_model() const {
    return model_;
  }

  /// Plans `request`. An unreachable goal or a colliding start is a status, never an exception.
  /// Throws `telos::InputError` for malformed input: a non-finite or out-of-limits start, a
  /// non-finite goal or non-unit orientation, an unknown planner name, a goal object out of
  /// range, non-positive resolutions or timing; and when the planner module is needed and
  /// cannot be loaded.
  [[nodiscard]] PlanResult plan(const PlanRequest& request) const;

 private:
  std::shared_ptr<const models::CollisionModel> model_;
};

}  // namespace telos::planners
