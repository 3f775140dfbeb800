#include "telos/scenarios/scenario_operator.hpp"

#include "telos/models/operator/operator_factory.hpp"
#include "telos/models/operator/simulated_operator.hpp"

namespace telos::scenarios {

std::unique_ptr<models::Operator> make_scenario_operator(const Scenario& s) {
  models::SimulatedOperatorConfig op;
  op.params = s.operator_params;
  op.goals = s.scene.goal_list();
  op.intent = s.intent;
  op.dt_s = s.trial.dt_s;
  op.source = s.source;
  op.model = s.operator_model;
  return models::make_operator(std::move(op), s.operator_log, s.interface);
}

}  // namespace telos::scenarios
