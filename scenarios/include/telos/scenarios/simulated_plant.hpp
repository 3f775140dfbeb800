#pragma once
/// @file The simulated arm of a trial (plant.hpp says where a plant sits in the tick).

#include <memory>
#include <vector>

#include "telos/scenarios/plant.hpp"

namespace telos::scenarios {

/// The simulated arm: `actuate` integrates the command over dt (`ResolvedRateController::
/// integrate`) unless the motion collides (`CollisionWorld::check_tick`, leaving out the intended
/// goal's object, or the object of a goal just given up while the hand is still inside it);
/// then the motion is rejected, the arm stays where it was, and the tick counts a collision.
/// `sense` has nothing to read: the arm is what the last `actuate` left. Trace columns:
/// `collision` (1 when this tick's motion was rejected), `collision_a`, `collision_b`.
class SimulatedPlant final : public Plant {
 public:
  /// A plant moving with `controller` in `collision`'s scene (both outlive the plant).
  SimulatedPlant(const models::ResolvedRateController& controller,
                 std::shared_ptr<const models::CollisionModel> collision);

  UpdateStatus sense(const PlantTick& tick, PlantState& plant) const override;
  UpdateStatus actuate(const PlantTick& tick, const Actuation& actuation,
                       PlantState& plant) const override;
  void declare_columns(std::vector<TraceColumn>* columns) const override;
  void record(const PlantTick& tick, const PlantState& plant, TraceRow& row) const override;

 private:
  const models::ResolvedRateController& controller_;
  std::shared_ptr<const models::CollisionModel> collision_;
};

/// The factory of `SimulatedPlant` (the default of `SimulationOptions::plant`).
[[nodiscard]] std::unique_ptr<const Plant> make_simulated_plant(const PlantParts& parts);

}  // namespace telos::scenarios
