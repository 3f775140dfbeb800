#include "telos/models/world/goal.hpp"

#include <cmath>
#include <set>

#include "telos/core/input_error.hpp"

namespace telos::models {

void validate_goals(std::span<const Goal> goals, std::string_view source) {
  const InputLocation where{std::string(source)};
  if (goals.empty()) throw InputError(where, "goals: expected at least one goal");
  std::set<std::string_view> seen;
  for (const Goal& g : goals) {
    if (g.name.empty()) throw InputError(where, "goals: every goal needs a non-empty name");
    if (!seen.insert(g.name).second) {
      throw InputError(where, "goals: duplicate goal name '" + g.name + "'");
    }
    if (!g.pose.position.allFinite()) {
      throw InputError(where, "goals: goal '" + g.name + "' has a non-finite position");
    }
    if (!g.pose.orientation.coeffs().allFinite() ||
        std::abs(g.pose.orientation.norm() - 1.0) > 1e-6) {
      throw InputError(where, "goals: goal '" + g.name + "' needs a unit quaternion orientation");
    }
  }
}

std::optional<std::size_t> find_goal(std::span<const Goal> goals, std::string_view name) {
  for (std::size_t i = 0; i < goals.size(); ++i) {
    if (goals[i].name == name) return i;
  }
  return std::nullopt;
}

}  // namespace telos::models
