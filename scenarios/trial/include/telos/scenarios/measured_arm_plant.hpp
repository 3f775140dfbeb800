#pragma once
/// @file The plant of hardware in the loop: the real arm behind a robot link (plant.hpp says
/// where a plant sits in the tick).

#include <memory>
#include <vector>

#include "telos/hardware/protocol.hpp"
#include "telos/scenarios/motion_guard.hpp"
#include "telos/scenarios/plant.hpp"

namespace telos::scenarios {

/// Where a `MeasuredArmPlant` reads the arm: the newest state the robot link delivered (the
/// bridge's latest accepted state packet), pointed at by the loop before each tick. The packet
/// must stay valid until the tick ends.
struct ArmMeasurement {
  const hardware::StatePacket* state = nullptr;
};

/// A real arm: `sense` writes the measured joints and gripper of `measurement` into
/// `plant.arm` (with its link frames, `PlantState::arm_frames`, and the collision world); `actuate`
/// does not move the arm — the robot does — but guards it: the command whose motion over the tick
/// would collide (`MotionGuard`) becomes zero joint velocities (the gripper rate stays) and counts
/// as a collision event, as in simulation. What goes to the robot is `PlantState::applied`. Same
/// trace columns as `SimulatedPlant`.
class MeasuredArmPlant final : public Plant {
 public:
  /// A plant reading `measurement` (which outlives it), guarding with `controller` in
  /// `collision`'s scene.
  MeasuredArmPlant(const ArmMeasurement& measurement,
                   const models::ResolvedRateController& controller,
                   std::shared_ptr<const models::CollisionModel> collision);

  /// Fails ("no measured arm state") when the loop pointed at no state.
  UpdateStatus sense(const PlantTick& tick, PlantState& plant) const override;
  UpdateStatus actuate(const PlantTick& tick, const Actuation& actuation,
                       PlantState& plant) const override;
  void declare_columns(std::vector<TraceColumn>* columns) const override;
  void record(const PlantTick& tick, const PlantState& plant, TraceRow& row) const override;

 private:
  const ArmMeasurement& measurement_;
  const models::MicoKinematics& kinematics_;
  MotionGuard guard_;
};

}  // namespace telos::scenarios
