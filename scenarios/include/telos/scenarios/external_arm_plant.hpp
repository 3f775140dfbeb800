#pragma once
/// @file A plant moved from outside the kernel (plant.hpp says where a plant sits in the tick).

#include <memory>
#include <vector>

#include "telos/scenarios/plant.hpp"

namespace telos::scenarios {

/// A plant whose arm is written from outside before each tick (through the context, by the
/// caller that talks to the robot) and whose command the caller reads from
/// `TickOutputs::joint_command` after the tick: `sense` and `actuate` do nothing, and there are
/// no trace columns (so `task.collisions` stays 0).
class ExternalArmPlant final : public Plant {
 public:
  UpdateStatus sense(const PlantTick& tick, PlantState& plant) const override;
  UpdateStatus actuate(const PlantTick& tick, const Actuation& actuation,
                       PlantState& plant) const override;
};

/// The factory of `ExternalArmPlant`.
[[nodiscard]] std::unique_ptr<const Plant> make_external_arm_plant(const PlantParts& parts);

}  // namespace telos::scenarios
