#pragma once
/// @file The simulated arm of a trial (plant.hpp says where a plant sits in the tick).

#include <memory>
#include <vector>

#include "telos/scenarios/motion_guard.hpp"
#include "telos/scenarios/plant.hpp"

namespace telos::scenarios {

/// The simulated arm: `actuate` integrates the command over dt (`ResolvedRateController::
/// integrate`) unless the motion collides (`MotionGuard`); then the motion is rejected, the arm
/// stays where it was, and the tick counts a collision. `sense` has nothing to read: the arm is
/// what the last `actuate` left, and so are its link frames (`PlantState::arm_frames`, computed
/// once per new configuration). Trace columns: the guard's `collision`, `collision_a`,
/// `collision_b`.
class SimulatedPlant final : public Plant {
 public:
  /// A plant moving with `controller` in `collision`'s scene (the controller outlives the plant).
  SimulatedPlant(const models::ResolvedRateController& controller,
                 std::shared_ptr<const models::CollisionModel> collision);

  UpdateStatus sense(const PlantTick& tick, PlantState& plant) const override;
  UpdateStatus actuate(const PlantTick& tick, const Actuation& actuation,
                       PlantState& plant) const override;
  void declare_columns(std::vector<TraceColumn>* columns) const override;
  void record(const PlantTick& tick, const PlantState& plant, TraceRow& row) const override;

 private:
  MotionGuard guard_;
};

/// The factory of `SimulatedPlant` (the default of `SimulationOptions::plant`).
[[nodiscard]] std::unique_ptr<const Plant> make_simulated_plant(const PlantParts& parts);

}  // namespace telos::scenarios
