#include "telos/models/operator/operator_factory.hpp"

#include <utility>

#include "telos/core/input_error.hpp"
#include "telos/models/inference/teleop_log.hpp"
#include "telos/models/operator/command_log_operator.hpp"

namespace telos::models {

std::unique_ptr<Operator> make_operator(SimulatedOperatorConfig config,
                                        const std::filesystem::path& log, InterfaceKind interface) {
  if (config.model != OperatorModel::kLog) {
    return std::make_unique<SimulatedOperator>(std::move(config));
  }
  const InputLocation where(config.source);
  if (interface != InterfaceKind::kJoystick)
    throw InputError(where,
                     "operator.model: log replays joystick commands; expected "
                     "interface.type: joystick");
  if (log.empty()) throw InputError(where, "operator.log: expected a log file for model log");
  const TeleopLog recorded = read_teleop_log(log, config.goals);
  return std::make_unique<CommandLogOperator>(logged_commands(recorded), config.goals.size(),
                                              config.dt_s, recorded.file);
}

}  // namespace telos::models
