#include "telos/models/assist/potential_field.hpp"

#include <cmath>

#include "telos/core/check.hpp"

namespace telos::models {

namespace {

Vec3 capped(const Vec3& v, double limit) {
  const double n = v.norm();
  return n > limit ? Vec3(v * (limit / n)) : v;
}

// Repulsion from a repeller at `o` (SPEC §6), zero outside ρ0 or at ρ = 0.
Vec3 repulsion(const Vec3& p, const Vec3& o, const PotentialFieldConfig& c) {
  const Vec3 d = p - o;
  const double rho = d.norm();
  if (!(rho < c.rho0) || rho <= 0.0) return Vec3::Zero();
  return c.k_repel * (1.0 / rho - 1.0 / c.rho0) / (rho * rho) * (d / rho);
}

}  // namespace

Vec3 rotation_error(const Quat& from, const Quat& to) {
  Quat q = to * from.conjugate();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // the shorter way round: angle in [0, π]
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // small angle: log ≈ 2 q.vec
  const double angle = 2.0 * std::atan2(s, q.w());
  return v * (angle / s);
}

Twist potential_field_twist(const Pose& end_effector, std::span<const Goal> goals,
                            std::size_t goal_index, std::span<const Vec3> obstacles,
                            const PotentialFieldConfig& config) {
  TELOS_CHECK(goal_index < goals.size(), "goal index in range");
  const Vec3& p = end_effector.position;
  Vec3 v = config.k_attract * (goals[goal_index].pose.position - p);
  for (std::size_t j = 0; j < goals.size(); ++j) {
    if (j != goal_index) v += repulsion(p, goals[j].pose.position, config);
  }
  for (const Vec3& o : obstacles) v += repulsion(p, o, config);
  Twist u;
  u.head<3>() = capped(v, config.v_max);
  if (config.rotation) {
    const Vec3 w = config.k_rotate *
                   rotation_error(end_effector.orientation, goals[goal_index].pose.orientation);
    u.tail<3>() = capped(w, config.w_max);
  } else {
    u.tail<3>().setZero();
  }
  return u;
}

void potential_field_twists(const Pose& end_effector, std::span<const Goal> goals,
                            std::span<const Vec3> obstacles, const PotentialFieldConfig& config,
                            std::span<Twist> out) {
  TELOS_CHECK(out.size() == goals.size(), "one twist per goal");
  for (std::size_t g = 0; g < goals.size(); ++g) {
    out[g] = potential_field_twist(end_effector, goals, g, obstacles, config);
  }
}

}  // namespace telos::models
