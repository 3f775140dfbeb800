#include "telos/scenarios/measured_arm_plant.hpp"

#include <utility>

namespace telos::scenarios {

MeasuredArmPlant::MeasuredArmPlant(const ArmMeasurement& measurement,
                                   const models::ResolvedRateController& controller,
                                   std::shared_ptr<const models::CollisionModel> collision)
    : measurement_(measurement),
      kinematics_(controller.kinematics()),
      guard_(controller, std::move(collision)) {}

UpdateStatus MeasuredArmPlant::sense(const PlantTick&, PlantState& plant) const {
  const hardware::StatePacket* state = measurement_.state;
  if (state == nullptr) return UpdateStatus::fail("plant: no measured arm state");
  models::ArmState arm;
  for (int j = 0; j < 6; ++j) arm.q[j] = state->joint_angle[static_cast<std::size_t>(j)];
  arm.gripper = state->gripper;
  plant.set_arm(arm, kinematics_);
  plant.world.set_state(plant.arm, plant.arm_frames);
  return UpdateStatus::ok();
}

UpdateStatus MeasuredArmPlant::actuate(const PlantTick& tick, const Actuation& actuation,
                                       PlantState& plant) const {
  plant.applied = actuation.command;
  models::LinkFrames to_frames;
  if (!guard_.check(tick, actuation, plant, &to_frames)) plant.applied.qdot.setZero();
  return UpdateStatus::ok();
}

void MeasuredArmPlant::declare_columns(std::vector<TraceColumn>* c) const {
  guard_.declare_columns(c);
}

void MeasuredArmPlant::record(const PlantTick& tick, const PlantState& plant, TraceRow& row) const {
  guard_.record(tick, plant, row);
}

}  // namespace telos::scenarios
