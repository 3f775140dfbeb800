#pragma once

#include <memory>

#include "telos/models/operator/operator_reference.hpp"
#include "telos/models/world/collision_world.hpp"
#include "telos/scenarios/scenario.hpp"

namespace telos::scenarios {

/// The reference provider a scenario's operator replans through: OMPL joint-space plans from
/// the planners library (`planner.name` an OMPL planner), or Cartesian straight lines
/// (`planner.name: straight-line`). OMPL references from the start configuration to every goal
/// are planned here, once, before any trial runs. Throws `telos::InputError` naming the
/// scenario and the goal when a goal has no reference from the start.
[[nodiscard]] std::unique_ptr<models::ReferenceProvider> make_reference_provider(
    const Scenario& scenario, std::shared_ptr<const models::CollisionModel> collision);

}  // namespace telos::scenarios
