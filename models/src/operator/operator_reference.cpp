#include "telos/models/operator/operator_reference.hpp"

#include <algorithm>
#include <array>

namespace telos::models {

double OperatorReference::progress_fraction(double progress_m) const {
  const double length = length_m();
  if (length <= 0.0) return 1.0;
  return std::clamp(progress_m / length, 0.0, 1.0);
}

std::string_view replan_status_name(ReplanStatus status) {
  constexpr std::array<std::string_view, 4> kNames = {"ok", "no-path", "invalid-start",
                                                      "invalid-goal"};
  return kNames[static_cast<std::size_t>(status)];
}

}  // namespace telos::models
