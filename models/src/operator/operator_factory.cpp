#include "telos/models/operator/operator_factory.hpp"

#include <utility>

#include "telos/core/input_error.hpp"
#include "telos/models/inference/teleop_log.hpp"
#include "telos/models/operator/command_log_operator.hpp"
#include "telos/models/operator/device_log.hpp"
#include "telos/models/operator/device_log_operator.hpp"

namespace telos::models {

namespace {

std::unique_ptr<Operator> make_device_log_operator(SimulatedOperatorConfig config,
                                                   const std::filesystem::path& log) {
  DeviceLog recorded = read_device_log(log);
  const std::vector<Goal> goals = config.goals;
  const double dt_s = config.dt_s;
  std::unique_ptr<Operator> schedule;
  if (!recorded.labelled) {
    // Without labels y_t is the scenario's: its operator's intent schedule, drawn as for a
    // simulated trial (the draw does not depend on the command model).
    config.model = OperatorModel::kBoltzmann;
    schedule = std::make_unique<SimulatedOperator>(std::move(config));
  }
  return std::make_unique<DeviceLogOperator>(std::move(recorded), goals, dt_s, std::move(schedule));
}

}  // namespace

std::unique_ptr<Operator> make_operator(SimulatedOperatorConfig config,
                                        const std::filesystem::path& log, InterfaceKind interface) {
  if (config.model != OperatorModel::kLog && config.model != OperatorModel::kDeviceLog) {
    return std::make_unique<SimulatedOperator>(std::move(config));
  }
  const InputLocation where(config.source);
  if (log.empty()) {
    throw InputError(where, "operator.log: expected a log file for model " +
                                std::string(operator_model_name(config.model)));
  }
  if (config.model == OperatorModel::kDeviceLog) {
    return make_device_log_operator(std::move(config), log);
  }
  if (interface != InterfaceKind::kJoystick)
    throw InputError(where,
                     "operator.model: log replays joystick commands; expected "
                     "interface.type: joystick");
  const TeleopLog recorded = read_teleop_log(log, config.goals);
  return std::make_unique<CommandLogOperator>(logged_commands(recorded), config.goals.size(),
                                              config.dt_s, recorded.file);
}

}  // namespace telos::models
