#pragma once
/// @file The arm a trial moves, as one seam: the simulated integrator (`SimulatedPlant`) or,
/// for hardware in the loop, a plant behind the robot link. A trial's kernel holds its plant as
/// two components at the two ends of the tick; everything between them is the same code
/// whatever the plant:
///
///     plant       Phase::kPlant (first)     plant.sense(tick, state.plant)
///                                           then state.plant.sensed = state.plant.arm
///                                           (trace: q1…q6, gripper)
///     …           perception … controller   read state.plant.sensed and its link frames
///                                           state.plant.arm_frames, write state.tick
///     integrate   Phase::kIntegrate         plant.actuate(tick, {joint command, y_t}, state.plant)
///                                           (trace: the plant's own columns)
///     task        Phase::kRecord            task_complete at state.plant.arm (its frames)
///
/// How to plug in another plant: `SimulationOptions::plant` is a factory called once when the
/// simulation is assembled, with the simulation's immutable models (`PlantParts`); the plant
/// it returns is shared by every trial of that simulation, so it is const and keeps its own
/// mutable per-trial state, if any, outside (e.g. in the link it talks to). The two plants:
/// `SimulatedPlant` (integrates the command unless its motion collides) and, for hardware in the
/// loop, `MeasuredArmPlant` (`sense` writes the measured joints and gripper into `plant.arm` and
/// the collision world; `actuate` guards the command and leaves what the robot is sent in
/// `plant.applied`). Both decide collisions with the one `MotionGuard`.

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "telos/core/component.hpp"
#include "telos/core/trace_sink.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"
#include "telos/models/world/collision_world.hpp"
#include "telos/scenarios/sim_state.hpp"

namespace telos::scenarios {

struct Scenario;

/// The tick a plant phase runs at.
struct PlantTick {
  std::int64_t tick = 0;
  double dt_s = 0.0;
};

/// What the integrate phase hands the plant: this tick's joint command and the operator's goal
/// (its object is the one the hand may close around).
struct Actuation {
  const models::JointCommand& command;
  std::size_t true_goal = 0;
};

/// An arm for the kernel to move (see the file comment). Implementations are immutable once
/// built and are called from many trials on many threads; every per-trial thing is in
/// `PlantState` (or, for hardware, in the link).
class Plant {
 public:
  virtual ~Plant() = default;

  /// The plant phase, first of the tick: bring `plant.arm` (with `plant.arm_frames`, and
  /// `plant.world`) to the arm as it is now. A failure ends the trial ("failed: plant: <why>").
  virtual UpdateStatus sense(const PlantTick& tick, PlantState& plant) const = 0;
  /// The integrate phase: apply this tick's command to the arm (a plant that moves `plant.arm`
  /// writes its `plant.arm_frames` too: `PlantState::set_arm`). A failure ends the trial.
  virtual UpdateStatus actuate(const PlantTick& tick, const Actuation& actuation,
                               PlantState& plant) const = 0;

  /// Appends the trace columns `record` fills (none by default).
  virtual void declare_columns(std::vector<TraceColumn>* /*columns*/) const {}
  /// Appends this plant's cells for the tick that just ran (one per declared column).
  virtual void record(const PlantTick& /*tick*/, const PlantState& /*plant*/,
                      TraceRow& /*row*/) const {}
};

/// The immutable models a plant factory may use: the scenario, the arm's controller (its
/// kinematics and limits) and the collision model of the scene.
struct PlantParts {
  const Scenario& scenario;
  const models::ResolvedRateController& controller;
  const std::shared_ptr<const models::CollisionModel>& collision;
};

/// Makes the plant of a simulation, once, when the simulation is assembled.
using PlantFactory = std::function<std::unique_ptr<const Plant>(const PlantParts& parts)>;

}  // namespace telos::scenarios
