#pragma once

#include <filesystem>
#include <memory>

#include "telos/models/operator/control_mode.hpp"
#include "telos/models/operator/operator.hpp"
#include "telos/models/operator/simulated_operator.hpp"

namespace telos::models {

/// The operator `config.model` names: a `SimulatedOperator` for `boltzmann`, `submovement` and
/// `correlated`; for `log`, a `CommandLogOperator` replaying the `telos infer`-format log at
/// `log` (read against `config.goals`), which needs the joystick; for `device-log`, a
/// `DeviceLogOperator` replaying the raw device log at `log` through any interface, y_t from
/// its `goal` labels or else from the scenario's intent (`config.intent`). Throws
/// `telos::InputError` (naming `config.source` or the log's file:line) for invalid parameters,
/// a missing or unreadable log, a command log without goal labels, a command log on the
/// Sip-N-Puff, or a device-log label that names no goal.
[[nodiscard]] std::unique_ptr<Operator> make_operator(SimulatedOperatorConfig config,
                                                      const std::filesystem::path& log,
                                                      InterfaceKind interface);

}  // namespace telos::models
