#include "telos/models/operator/operator.hpp"

namespace telos::models {

std::string_view operator_status_name(OperatorStatus status) {
  constexpr std::array<std::string_view, 6> kNames = {"moving", "switching-mode", "grasping",
                                                      "done",   "no-reference",   "log-ended"};
  return kNames[static_cast<std::size_t>(status)];
}

}  // namespace telos::models
