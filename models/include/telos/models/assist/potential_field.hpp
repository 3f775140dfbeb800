#pragma once

#include <cstddef>
#include <span>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"
#include "telos/models/world/goal.hpp"

namespace telos::models {

/// Gains and limits of the potential-field autonomy policy, with their defaults (docs/model.md).
struct PotentialFieldConfig {
  double k_attract = 1.0;  ///< k_a (1/s)
  double k_repel = 2e-5;   ///< k_r (m³/s)
  double rho0 = 0.15;      ///< ρ0: repellers act within this distance (m)
  double v_max = 0.15;     ///< linear speed limit (m/s)
  double k_rotate = 1.0;   ///< k_w (1/s)
  double w_max = 0.5;      ///< angular speed limit (rad/s)
  bool rotation = true;    ///< false: the rotational part is zero (logs without orientation)
};

/// The autonomy command u_r(g) = [v; w] toward goal `goal_index` (docs/model.md): attraction to it,
/// repulsion from every other goal and from each of `obstacles` within ρ0, linear part capped at
/// v_max; rotation k_w·log(R_g R_eeᵀ)^∨ capped at w_max. A repeller exactly at the end effector
/// (ρ = 0) has no direction and is skipped.
/// @pre goal_index < goals.size().
[[nodiscard]] Twist potential_field_twist(const Pose& end_effector, std::span<const Goal> goals,
                                          std::size_t goal_index, std::span<const Vec3> obstacles,
                                          const PotentialFieldConfig& config = {});

/// u_r(g) for every goal into `out`. @pre out.size() == goals.size(). Does not allocate.
void potential_field_twists(const Pose& end_effector, std::span<const Goal> goals,
                            std::span<const Vec3> obstacles, const PotentialFieldConfig& config,
                            std::span<Twist> out);

/// The axis-angle vector log(R_to R_fromᵀ)^∨ of the rotation taking `from` to `to` (rad), with
/// angle in [0, π].
[[nodiscard]] Vec3 rotation_error(const Quat& from, const Quat& to);

}  // namespace telos::models
