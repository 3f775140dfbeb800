#include "telos/models/assist/potential_field.hpp"

#include <array>
#include <cmath>

#include "telos/core/check.hpp"

namespace telos::models {

namespace {

Vec3 capped(const Vec3& v, double limit) {
  const double n = v.norm();
  return n > limit ? Vec3(v * (limit / n)) : v;
}

// Repulsion from a repeller at `o` (docs/model.md, "Autonomy policy"), zero outside ρ0 or at ρ = 0.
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

namespace {

// Whether a repeller at `o` pushes at `p`: exactly when `repulsion` is not zero.
bool repels(const Vec3& p, const Vec3& o, const PotentialFieldConfig& c) {
  const double rho = (p - o).norm();
  return rho < c.rho0 && rho > 0.0;
}

// Repellers that push, in goal-then-obstacle order, a chunk at a time (on the stack, so the
// batch never allocates however many there are).
constexpr std::size_t kRepellerChunk = 32;
constexpr std::size_t kNotAGoal = static_cast<std::size_t>(-1);

struct RepellerChunk {
  std::array<std::size_t, kRepellerChunk> goal{};  // its goal index, kNotAGoal for an obstacle
  std::array<Vec3, kRepellerChunk> push;
  std::size_t size = 0;
};

// Adds the chunk's pushes to every goal's sum but its own, in order.
void add_chunk(const RepellerChunk& chunk, std::span<Twist> out) {
  if (chunk.size == 0) return;
  for (std::size_t g = 0; g < out.size(); ++g) {
    Vec3 v = out[g].head<3>();
    for (std::size_t t = 0; t < chunk.size; ++t) {
      if (chunk.goal[t] != g) v += chunk.push[t];
    }
    out[g].head<3>() = v;
  }
}

}  // namespace

void potential_field_twists(const Pose& end_effector, std::span<const Goal> goals,
                            std::span<const Vec3> obstacles, const PotentialFieldConfig& config,
                            std::span<Twist> out) {
  TELOS_CHECK(out.size() == goals.size(), "one twist per goal");
  const std::size_t n = goals.size();
  const Vec3& p = end_effector.position;
  // The same sums as potential_field_twist for each goal, bit for bit, in O(n + n·r) for r
  // repellers within ρ0 instead of O(n²): the repellers that push are found once (they do not
  // depend on the goal) and added in the same order. The ones left out would each add +0, which
  // changes a sum only when it is −0 (to +0, as the first addend of any kind does); one +0 added
  // up front does the same.
  const bool any_repeller = n > 1 || !obstacles.empty();
  for (std::size_t g = 0; g < n; ++g) {
    Vec3 v = config.k_attract * (goals[g].pose.position - p);
    if (any_repeller) v += Vec3::Zero();
    out[g].head<3>() = v;
  }
  RepellerChunk chunk;
  const auto push = [&](std::size_t goal, const Vec3& o) {
    if (!repels(p, o, config)) return;
    chunk.goal[chunk.size] = goal;
    chunk.push[chunk.size] = repulsion(p, o, config);
    if (++chunk.size == kRepellerChunk) {
      add_chunk(chunk, out);
      chunk.size = 0;
    }
  };
  for (std::size_t j = 0; j < n; ++j) push(j, goals[j].pose.position);
  for (const Vec3& o : obstacles) push(kNotAGoal, o);
  add_chunk(chunk, out);
  for (std::size_t g = 0; g < n; ++g) {
    out[g].head<3>() = capped(out[g].head<3>(), config.v_max);
    if (config.rotation) {
      const Vec3 w =
          config.k_rotate * rotation_error(end_effector.orientation, goals[g].pose.orientation);
      out[g].tail<3>() = capped(w, config.w_max);
    } else {
      out[g].tail<3>().setZero();
    }
  }
}

}  // namespace telos::models
