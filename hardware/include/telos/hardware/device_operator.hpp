#pragma once

#include <memory>

#include "telos/hardware/input_device.hpp"
#include "telos/hardware/input_sample.hpp"
#include "telos/models/operator/device_signal.hpp"
#include "telos/models/operator/operator.hpp"

namespace telos::hardware {

/// The raw device signal of one sample (docs/operator.md, "Control interfaces"): the three
/// joystick axes, the mode button (held, or pressed since the previous poll: a press shorter
/// than a tick still counts), the number of presses since the previous poll (each one a mode
/// switch) and the Sip-N-Puff pressure.
[[nodiscard]] models::DeviceSignal device_signal(const InputSample& sample);

/// A person at a real input device (evdev, ROS /joy, a recorded device log) as an operator of
/// the operator family: interchangeable with a simulated or a replayed operator, so a trial's
/// operator phase is the same code whoever operates. Each `step` polls the device once and
/// passes its signal on (`device_signal`); the true goal y_t follows the intent schedule that
/// `schedule`'s initial state draws (the scenario's operator: `operator.goal`, or its intent
/// schedule), since nothing can read a person's intent. The status is always `kMoving`. A failed
/// device reads neutral (the interface sees no motion) and stays failed (`InputDevice`).
///
/// The operator is const like every operator; the device it polls is the one mutable thing it
/// refers to, so it serves one trial at a time.
class DeviceOperator final : public models::Operator {
 public:
  /// `device` outlives the operator. Throws nothing.
  DeviceOperator(InputDevice& device, std::unique_ptr<models::Operator> schedule);

  /// The schedule operator's initial state (it draws the intent schedule from `rng`).
  [[nodiscard]] models::OperatorState initial_state(RandomStream& rng) const override;
  /// Polls the device; allocates nothing.
  [[nodiscard]] models::OperatorOutput step(const models::OperatorInput& input,
                                            const models::ControlInterface& interface,
                                            const models::InterfaceState& display,
                                            const models::ReferenceProvider& references,
                                            models::OperatorState* state,
                                            RandomStream& rng) const override;
  /// The device this operator reads.
  [[nodiscard]] const InputDevice& device() const { return *device_; }

 private:
  InputDevice* device_;
  std::unique_ptr<models::Operator> schedule_;
};

}  // namespace telos::hardware
