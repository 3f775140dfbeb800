#include "telos/models/operator/teleop_step.hpp"

#include "telos/core/check.hpp"

namespace telos::models {

TeleopState make_teleop_state(const Operator& op, const ControlInterface& interface,
                              RandomStream& rng) {
  return {op.initial_state(rng), interface.initial_state()};
}

TeleopOutput teleop_step(const Operator& op, const ControlInterface& interface,
                         const ReferenceProvider& references, const OperatorInput& input,
                         TeleopState* state, RandomStream& rng) {
  TELOS_CHECK(state != nullptr, "teleop_step needs a state");
  TeleopOutput out;
  out.op = op.step(input, interface, state->interface, references, &state->op, rng);
  out.interface = interface.step(out.op.signal, input.tick, &state->interface);
  return out;
}

}  // namespace telos::models
