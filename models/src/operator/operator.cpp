#include "telos/models/operator/operator.hpp"

#include "telos/core/check.hpp"

namespace telos::models {

std::string_view operator_status_name(OperatorStatus status) {
  constexpr std::array<std::string_view, 6> kNames = {"moving", "switching-mode", "grasping",
                                                      "done",   "no-reference",   "log-ended"};
  return kNames[static_cast<std::size_t>(status)];
}

OperatorOutput begin_scheduled_tick(const OperatorInput& input, OperatorState* state) {
  TELOS_CHECK(state != nullptr, "an operator step needs a state");
  TELOS_CHECK(input.tick == state->last_tick + 1, "operator steps must come once per tick");
  state->last_tick = input.tick;
  OperatorOutput out;
  out.intended_goal = state->schedule.goal_at(input.tick);
  return out;
}

}  // namespace telos::models
