#pragma once
// Requests and byte dumps shared by the planner tests and the plan probe.

#include <cstdio>
#include <cstring>
#include <string>

#include "models/world/scene_test_support.hpp"
#include "telos/planners/reference_planner.hpp"

namespace telos::testing {

/// The Kinova home pose: collision-free in the tabletop scene.
inline Joints home_configuration() {
  return (Joints() << 4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233).finished();
}

/// A plan from home to goal `goal` of `scene`, with seed `seed` and the defaults otherwise.
inline planners::PlanRequest goal_request(const models::Scene& scene, std::size_t goal,
                                          std::uint64_t seed) {
  planners::PlanRequest r;
  r.start.q = home_configuration();
  r.goal = scene.goals().at(goal).goal.pose;
  r.goal_object = scene.goal_object(goal);
  r.seed = seed;
  return r;
}

inline void append_hex(std::string* out, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  char buf[3];
  for (std::size_t i = 0; i < size; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", bytes[i]);
    out->append(buf, 2);
  }
}

/// Every bit of a plan's outcome: status, waypoints, waypoint times and every tick sample.
inline std::string plan_bytes(const planners::PlanResult& r) {
  std::string out = std::string(planners::plan_status_name(r.status)) + ":";
  if (!r.trajectory) return out;
  for (const Joints& q : r.trajectory->waypoints()) append_hex(&out, q.data(), sizeof(double) * 6);
  out += ":";
  for (const double t : r.trajectory->waypoint_times()) append_hex(&out, &t, sizeof t);
  out += ":";
  for (const planners::TrajectoryPoint& p : r.trajectory->samples()) {
    append_hex(&out, p.q.data(), sizeof(double) * 6);
    append_hex(&out, p.end_effector.position.data(), sizeof(double) * 3);
    append_hex(&out, &p.arc_length_m, sizeof(double));
  }
  return out;
}

}  // namespace telos::testing
