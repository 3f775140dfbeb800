#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "telos/models/operator/operator_reference.hpp"
#include "telos/models/world/collision_world.hpp"
#include "telos/scenarios/replay_source.hpp"
#include "telos/scenarios/replay_trace.hpp"
#include "telos/scenarios/scenario.hpp"

namespace telos::scenarios {

/// What a replay shows besides the trace and the scene.
struct ReplayDataOptions {
  std::string title;  ///< the page's title
  /// Plans the reference path of each stretch of the trace with one true goal (from that
  /// stretch's first joints, as the simulated operator replans); none: no reference paths.
  const models::ReferenceProvider* references = nullptr;
  double path_step_m = 0.01;  ///< spacing of the exported reference path points (m)
};

/// The data of a replay page (format in docs/replay.md): the arm's link shapes and, per tick,
/// their poses from the collision model's own shape model (`models::arm_shapes`), the table and
/// objects, the goals, and every trace column the page shows — every estimator of the trace,
/// mode, operator state, u_h, u_blend, α, the true goal, collisions with their pair, and the
/// reference paths. Throws `telos::InputError` naming the trace when its goals are not the
/// scenario's, or a row names an unknown goal.
[[nodiscard]] nlohmann::json replay_data(const ReplayTrace& trace, const Scenario& scenario,
                                         const models::CollisionModel& model,
                                         const ReplayDataOptions& options);

/// Reads `source.trace`, builds the scenario's collision model and (when `plan_references`) its
/// reference provider, and returns `replay_data` with `source.title`. Throws `telos::InputError`
/// for a trace that cannot be read or does not fit the scenario.
[[nodiscard]] nlohmann::json replay_data_of(const ReplaySource& source, bool plan_references);

}  // namespace telos::scenarios
