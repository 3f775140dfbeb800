#include "telos/core/component.hpp"

namespace telos {

std::string_view phase_name(Phase phase) {
  switch (phase) {
    case Phase::kPlant:
      return "plant";
    case Phase::kPerception:
      return "perception";
    case Phase::kOperator:
      return "operator";
    case Phase::kAutonomy:
      return "autonomy";
    case Phase::kObservation:
      return "observation";
    case Phase::kEstimation:
      return "estimation";
    case Phase::kArbitration:
      return "arbitration";
    case Phase::kController:
      return "controller";
    case Phase::kIntegrate:
      return "integrate";
    case Phase::kRecord:
      return "record";
  }
  return "unknown";
}

}  // namespace telos
