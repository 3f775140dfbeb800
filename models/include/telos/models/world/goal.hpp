#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "telos/core/pose.hpp"

namespace telos::models {

/// The largest |coordinate| (m) of a position telos reads from a goal or a log row: 1 km, far
/// beyond the arm's 0.7 m reach. Bounding it keeps every distance and likelihood term finite.
inline constexpr double kMaxPositionM = 1e3;

/// A goal the operator may be reaching for: a named 6-D approach/grasp pose in the base frame.
struct Goal {
  std::string name;  ///< unique within a scenario
  Pose pose;
};

/// Checks a goal set: at least one goal, non-empty unique names, finite positions, unit
/// quaternions (within 1e-6). Throws `telos::InputError` naming `source` and the goal.
void validate_goals(std::span<const Goal> goals, std::string_view source);

/// The index of the goal called `name`, or nothing.
[[nodiscard]] std::optional<std::size_t> find_goal(std::span<const Goal> goals,
                                                   std::string_view name);

}  // namespace telos::models
