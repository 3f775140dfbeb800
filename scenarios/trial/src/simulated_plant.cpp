#include "telos/scenarios/simulated_plant.hpp"

#include <utility>

namespace telos::scenarios {

SimulatedPlant::SimulatedPlant(const models::ResolvedRateController& controller,
                               std::shared_ptr<const models::CollisionModel> collision)
    : guard_(controller, std::move(collision)) {}

UpdateStatus SimulatedPlant::sense(const PlantTick&, PlantState&) const {
  return UpdateStatus::ok();  // the arm is what the last actuation left
}

UpdateStatus SimulatedPlant::actuate(const PlantTick& tick, const Actuation& actuation,
                                     PlantState& plant) const {
  plant.applied = actuation.command;
  models::LinkFrames to_frames;
  if (const auto to = guard_.check(tick, actuation, plant, &to_frames)) {
    plant.arm = *to;
    plant.arm_frames = to_frames;  // `set_arm(*to)`'s frames, computed once by the guard
  } else {
    plant.applied.qdot.setZero();
  }
  return UpdateStatus::ok();
}

void SimulatedPlant::declare_columns(std::vector<TraceColumn>* c) const {
  guard_.declare_columns(c);
}

void SimulatedPlant::record(const PlantTick& tick, const PlantState& plant, TraceRow& row) const {
  guard_.record(tick, plant, row);
}

std::unique_ptr<const Plant> make_simulated_plant(const PlantParts& parts) {
  return std::make_unique<const SimulatedPlant>(parts.controller, parts.collision);
}

}  // namespace telos::scenarios
