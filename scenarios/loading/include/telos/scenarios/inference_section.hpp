#pragma once
/// @file The `goals` and `inference` sections, shared by scenario files and `telos infer`'s
/// goal files.
///
/// A goal: `{name: cup, position: [x, y, z], orientation: [qw, qx, qy, qz]}` (m; a unit
/// quaternion, normalised when within 1e-6 of unit) or `rpy: [roll, pitch, yaw]` (rad, the
/// rotation Rz(yaw) Ry(pitch) Rx(roll)) instead of `orientation`; without either the goal's
/// orientation is the identity.

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "telos/core/pose.hpp"
#include "telos/models/inference/inference_config.hpp"
#include "telos/models/world/goal.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// The orientation of a map with an optional `orientation` (quaternion) or `rpy` key; identity
/// when it has neither. Throws `telos::InputError` at the key for a non-unit quaternion, or when
/// both keys are given.
[[nodiscard]] Quat read_orientation(const YamlNode& node);

/// One goal entry. `extra_keys` are further keys the caller reads itself (e.g. "object").
[[nodiscard]] models::Goal read_goal(const YamlNode& node,
                                     std::initializer_list<std::string_view> extra_keys = {});

/// A `goals:` list: at least one goal, unique names (`models::validate_goals`), each error at
/// its entry. `extra_keys` as for `read_goal`.
[[nodiscard]] std::vector<models::Goal> read_goals(
    const YamlNode& list, std::initializer_list<std::string_view> extra_keys = {});

/// An `inference:` map for `n_goals` goals: keys `delta`, `beta`, `kappa`, `max_distance`,
/// `window_s`, `memory_cost_scale`, `delta1`, `delta2`, `delta3`, `rate_hz`, `subspace`
/// (`active-mode` | `full`) and `prior` (one positive weight per goal, in goal order). Every
/// value is checked (`models::InferenceConfig::validate`) with the error at its line.
[[nodiscard]] models::InferenceConfig read_inference(const YamlNode& node, std::size_t n_goals);

/// The `goals` and `inference` sections of a goal file (or of a full scenario file: its other
/// top-level sections are left to the scenario loader), as `telos infer` and the fits read it.
struct GoalFile {
  std::vector<models::Goal> goals;
  models::InferenceConfig config;
};

/// Reads the goal file at `path` with `overrides` ("key.path=value", as `--set` gives them).
/// Throws `telos::InputError` with file:line:column for every problem, including a
/// configuration invalid for the goal count.
[[nodiscard]] GoalFile load_goal_file(const std::filesystem::path& path,
                                      const std::vector<std::string>& overrides);

}  // namespace telos::scenarios
