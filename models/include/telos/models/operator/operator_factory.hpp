#pragma once

#include <filesystem>
#include <memory>

#include "telos/models/operator/control_mode.hpp"
#include "telos/models/operator/operator.hpp"
#include "telos/models/operator/simulated_operator.hpp"

namespace telos::models {

/// The operator `config.model` names: a `SimulatedOperator` for `boltzmann`, `submovement` and
/// `correlated`; for `log`, a `CommandLogOperator` replaying the `telos infer`-format log at
/// `log` (read against `config.goals`), which needs the joystick. Throws `telos::InputError`
/// (naming `config.source` or the log's file:line) for invalid parameters, an unreadable log, a
/// log without goal labels, or a log on the Sip-N-Puff.
[[nodiscard]] std::unique_ptr<Operator> make_operator(SimulatedOperatorConfig config,
                                                      const std::filesystem::path& log,
                                                      InterfaceKind interface);

}  // namespace telos::models
