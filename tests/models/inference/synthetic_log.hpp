#pragma once
// A point-mass operator for tests and benchmarks: the end effector moves at constant speed
// toward the current true goal, the command direction is Boltzmann-rational (β_true) about the
// straight line or, with `follow_field`, about the autonomy command u_r(true goal) — RBII-2's own
// action model, which compares u_h with u_r and so also sees the other goals' repulsion — and
// the intent may change once or cycle.

#include <cstddef>
#include <string>
#include <vector>

#include "telos/core/boltzmann_direction.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/models/inference/inference_input.hpp"

namespace telos::models::testing {

struct SyntheticRow {
  double t = 0.0;
  Pose pose;
  Twist u_h = Twist::Zero();
  std::vector<Twist> u_r;
  std::size_t true_goal = 0;
};

struct SyntheticOptions {
  std::size_t steps = 60;
  double dt = 0.1;         // s per inference step
  double speed = 0.1;      // m/s
  double beta_true = 0.0;  // 0: commands point straight at the goal
  std::size_t first_goal = 0;
  std::size_t second_goal = 0;  // the goal after the change of intent
  std::size_t change_step = 0;  // 0: no change of intent
  std::size_t cycle_steps = 0;  // > 0: the goal moves on to the next one every this many steps
  std::size_t idle_every = 0;   // > 0: every this many steps the command is zero (the arm moves on)
  bool follow_field = false;    // the mean direction is u_r(true goal)'s, not the straight line's
  Vec3 start = Vec3::Zero();
};

inline std::vector<SyntheticRow> synthetic_log(const std::vector<Goal>& goals,
                                               const SyntheticOptions& o, RandomStream& rng) {
  std::vector<SyntheticRow> rows;
  Vec3 p = o.start;
  PotentialFieldConfig field;
  field.rotation = false;
  for (std::size_t i = 0; i < o.steps; ++i) {
    SyntheticRow r;
    r.t = static_cast<double>(i) * o.dt;
    r.true_goal = (o.change_step > 0 && i >= o.change_step) ? o.second_goal : o.first_goal;
    if (o.cycle_steps > 0) r.true_goal = (o.first_goal + i / o.cycle_steps) % goals.size();
    r.pose.position = p;
    r.u_r.resize(goals.size());
    potential_field_twists(r.pose, goals, {}, field, r.u_r);
    const Vec3 to_goal = o.follow_field ? Vec3(r.u_r[r.true_goal].head<3>())
                                        : Vec3(goals[r.true_goal].pose.position - p);
    Vec3 dir = to_goal.norm() > 1e-6 ? Vec3(to_goal.normalized()) : Vec3::UnitX();
    if (o.beta_true > 0.0) {
      SmallVec mean(3);
      mean << dir.x(), dir.y(), dir.z();
      const SmallVec s = sample_boltzmann_direction(mean, o.beta_true, rng);
      dir = Vec3(s[0], s[1], s[2]);
    }
    r.u_h.head<3>() = o.speed * dir;
    if (o.idle_every > 0 && i % o.idle_every == o.idle_every - 1) r.u_h = Twist::Zero();
    rows.push_back(r);
    p += o.speed * o.dt * dir;
  }
  return rows;
}

// Three goals 0.4 m from the origin's neighbourhood, named A, B, C (the fit tests' scene).
inline std::vector<Goal> three_goals() {
  std::vector<Goal> g(3);
  const Vec3 p[3] = {Vec3(0.4, 0.2, 0.0), Vec3(0.4, -0.2, 0.0), Vec3(0.3, 0.0, 0.25)};
  for (int i = 0; i < 3; ++i) {
    g[i].name = std::string(1, static_cast<char>('A' + i));
    g[i].pose.position = p[i];
  }
  return g;
}

inline InferenceInput input_of(const SyntheticRow& r, const std::vector<Goal>& goals) {
  InferenceInput in;
  in.time_s = r.t;
  in.end_effector = r.pose;
  in.user_twist = r.u_h;
  in.mode = ControlMode::kTranslation;
  in.autonomy_twists = r.u_r;
  in.goals = goals;
  return in;
}

}  // namespace telos::models::testing
