#include "telos/hardware/device_operator.hpp"

#include <utility>

#include "telos/core/check.hpp"

namespace telos::hardware {

models::DeviceSignal device_signal(const InputSample& sample) {
  models::DeviceSignal s;
  s.axes = {sample.x, sample.y, sample.twist};
  s.button = sample.mode_button || sample.mode_presses > 0;
  s.presses = sample.mode_presses;
  s.pressure = sample.pressure;
  return s;
}

DeviceOperator::DeviceOperator(InputDevice& device, std::unique_ptr<models::Operator> schedule)
    : device_(&device), schedule_(std::move(schedule)) {
  TELOS_CHECK(schedule_ != nullptr, "a device operator needs the operator of its schedule");
}

models::OperatorState DeviceOperator::initial_state(RandomStream& rng) const {
  return schedule_->initial_state(rng);
}

models::OperatorOutput DeviceOperator::step(const models::OperatorInput& input,
                                            const models::ControlInterface&,
                                            const models::InterfaceState&,
                                            const models::ReferenceProvider&,
                                            models::OperatorState* state, RandomStream&) const {
  TELOS_CHECK(state != nullptr, "a device operator needs a state");
  state->last_tick = input.tick;
  models::OperatorOutput out;
  out.signal = device_signal(device_->poll());
  out.intended_goal = state->schedule.goal_at(input.tick);
  out.status = models::OperatorStatus::kMoving;
  return out;
}

}  // namespace telos::hardware
