#include "telos/models/operator/operator_model.hpp"

#include <array>

namespace telos::models {

namespace {

constexpr std::array<std::string_view, 5> kNames = {"boltzmann", "submovement", "correlated", "log",
                                                    "device-log"};

}  // namespace

std::string_view operator_model_name(OperatorModel model) {
  return kNames[static_cast<std::size_t>(model)];
}

std::optional<OperatorModel> parse_operator_model(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<OperatorModel>(i);
  }
  return std::nullopt;
}

}  // namespace telos::models
