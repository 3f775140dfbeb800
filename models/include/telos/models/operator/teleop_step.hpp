#pragma once

#include "telos/models/operator/control_interface.hpp"
#include "telos/models/operator/operator.hpp"

namespace telos::models {

/// The operator's and the interface's state together: what a simulation keeps in its context.
struct TeleopState {
  OperatorState op;
  InterfaceState interface;
};

/// One tick of operator and interface.
struct TeleopOutput {
  OperatorOutput op;          ///< raw signal, true goal, operator status, replanning
  InterfaceOutput interface;  ///< active mode, u_h, gripper rate, mode-switch event
};

/// The start-of-trial state of `op` on `interface` (draws the intent schedule from `rng`).
[[nodiscard]] TeleopState make_teleop_state(const Operator& op, const ControlInterface& interface,
                                            RandomStream& rng);

/// Runs `op` (looking at the interface's current state) and feeds its raw signal through
/// `interface`: the operator phase of a tick. Throws `telos::InputError` for an invalid raw
/// signal (naming the device and the tick). Allocates nothing except when the operator replans.
[[nodiscard]] TeleopOutput teleop_step(const Operator& op, const ControlInterface& interface,
                                       const ReferenceProvider& references,
                                       const OperatorInput& input, TeleopState* state,
                                       RandomStream& rng);

}  // namespace telos::models
