#pragma once

#include <memory>

#include "telos/models/operator/operator.hpp"
#include "telos/scenarios/scenario.hpp"

namespace telos::scenarios {

/// The operator `scenario`'s `operator` section names (`models::make_operator`): a simulated
/// operator of `operator.model`, or the replay of the command log or raw device log at
/// `operator.log`, read and checked here. Throws `telos::InputError` (naming the scenario, or the
/// log's file:line:column) for invalid parameters or an unreadable or bad log.
[[nodiscard]] std::unique_ptr<models::Operator> make_scenario_operator(const Scenario& scenario);

}  // namespace telos::scenarios
