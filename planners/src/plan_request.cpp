#include "telos/planners/plan_request.hpp"

#include <bit>

namespace telos::planners {

std::string_view plan_status_name(PlanStatus status) {
  switch (status) {
    case PlanStatus::kExact:
      return "exact";
    case PlanStatus::kApproximate:
      return "approximate";
    case PlanStatus::kNoIkSolution:
      return "no_ik_solution";
    case PlanStatus::kStartInCollision:
      return "start_in_collision";
    case PlanStatus::kNoPath:
      return "no_path";
  }
  return "unknown";
}

namespace {
struct Digest {
  std::uint64_t h = 0x9a7e5d1c3b2f4e60ULL;
  void add(std::uint64_t x) { h = mix64(h ^ x); }
  void add(double x) { add(std::bit_cast<std::uint64_t>(x)); }
  template <class V>
  void add_all(const V& v) {
    for (int i = 0; i < v.size(); ++i) add(static_cast<double>(v[i]));
  }
};
}  // namespace

std::uint64_t request_digest(const PlanRequest& r) {
  Digest d;
  d.add_all(r.start.q);
  d.add(r.start.gripper);
  d.add_all(r.goal.position);
  d.add_all(r.goal.orientation.coeffs());
  d.add(static_cast<std::uint64_t>(r.goal_object.has_value()));
  d.add(static_cast<std::uint64_t>(r.goal_object.value_or(0)));
  // Mixed in only when set, so that every pose request keeps the digest it always had.
  if (r.goal_configuration) d.add_all(*r.goal_configuration);
  d.add(r.approach_distance_m);
  d.add(r.approach_step_m);
  d.add(hash_name(r.planner));
  d.add(static_cast<std::uint64_t>(r.max_iterations));
  d.add(r.time_budget_s);
  d.add(static_cast<std::uint64_t>(r.simplify));
  d.add(r.seed);
  d.add(static_cast<std::uint64_t>(r.ik.random_seeds));
  d.add(static_cast<std::uint64_t>(r.ik.max_iterations));
  d.add(r.ik.position_tolerance_m);
  d.add(r.ik.orientation_tolerance_rad);
  d.add(r.ik.damping);
  d.add(r.ik.max_step_rad);
  d.add(r.ik.distinct_rad);
  d.add(r.timing.dt_s);
  d.add(r.timing.velocity_scale);
  d.add(r.timing.max_linear_speed);
  d.add_all(r.timing.limits.max_speed);
  d.add(r.timing.limits.j2_min);
  d.add(r.timing.limits.j2_max);
  d.add(r.timing.limits.j3_min);
  d.add(r.timing.limits.j3_max);
  d.add(r.timing.limits.gripper_max_rate);
  d.add(r.motion_resolution_m);
  return d.h;
}

}  // namespace telos::planners
