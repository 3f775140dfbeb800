#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"
#include "telos/planners/inverse_kinematics.hpp"
#include "telos/planners/reference_trajectory.hpp"

namespace telos::planners {

/// How a plan ended. Only `kExact` and `kApproximate` carry a trajectory.
enum class PlanStatus : std::uint8_t {
  kExact,             ///< reaches the goal pose (through the approach pose)
  kApproximate,       ///< ends at the planner's closest state to the approach pose; no approach
  kNoIkSolution,      ///< no collision-free configuration reaches the approach pose
  kStartInCollision,  ///< the start configuration collides
  kNoPath,            ///< the planner found nothing, or every straight approach is blocked
};

/// "exact", "approximate", "no_ik_solution", "start_in_collision", "no_path".
[[nodiscard]] std::string_view plan_status_name(PlanStatus status);

/// What to plan: from a start state to a goal pose, with the planner's knobs. Everything that
/// influences the result is in here (the plan cache keys on all of it).
struct PlanRequest {
  models::ArmState start;  ///< start configuration and gripper closure (held while planning)
  Pose goal;               ///< the grasp pose; z of its frame is the approach (grasp) axis
  /// The scene object the goal grasps (index into `Scene::objects()`): the straight approach
  /// and the goal configuration may touch it. Nothing for a free goal.
  std::optional<std::size_t> goal_object;
  /// When set, plan to this configuration (rad) instead of to `goal`: no IK and no approach
  /// (`goal` is then only checked to be a valid pose). Used to bring a real arm to a
  /// scenario's start before a hardware-in-the-loop trial.
  std::optional<Joints> goal_configuration;
  /// Back-off of the approach (pre-grasp) pose along −z of the goal frame (m); 0: none.
  double approach_distance_m = 0.10;
  /// Spacing of the straight approach's waypoints (m).
  double approach_step_m = 0.005;
  /// An OMPL geometric planner that repeats under a fixed seed: "RRTConnect" (default), "RRT",
  /// "RRTstar", "BiEST", "LazyPRM".
  std::string planner = "RRTConnect";
  /// Planner iterations (termination-condition evaluations) before it stops. Deterministic.
  std::uint32_t max_iterations = 20000;
  /// Wall-clock budget (s) on top of the iterations; 0 = none. A budget makes plans depend on
  /// machine load: never use it where results must repeat.
  double time_budget_s = 0.0;
  bool simplify = true;  ///< shortcut and smooth the planner's path
  /// Seed of every random choice of this plan (IK seeds, sampling, simplification).
  std::uint64_t seed = 1;
  IkOptions ik;
  TimingOptions timing;
  /// Collision-check resolution along joint-space segments (m of any arm point's motion). A
  /// link (radius >= 1.5 cm) overlaps a 2 cm object over 5 cm of its motion, so 1 cm steps
  /// cannot pass through one.
  double motion_resolution_m = 0.01;
};

/// The outcome of a plan.
struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  /// The timed reference, for kExact and kApproximate; null otherwise.
  std::shared_ptr<const ReferenceTrajectory> trajectory;
  /// The configuration planned to (the approach pose's IK solution), when one was found.
  std::optional<Joints> approach_configuration;
  int ik_solutions = 0;          ///< distinct collision-free approach configurations found
  std::uint32_t iterations = 0;  ///< planner iterations used
  std::string message;           ///< one line on what happened
};

/// A 64-bit digest of every field of `request` (bit patterns of the numbers, the planner's
/// name): equal requests give equal digests on every platform.
[[nodiscard]] std::uint64_t request_digest(const PlanRequest& request);

}  // namespace telos::planners
