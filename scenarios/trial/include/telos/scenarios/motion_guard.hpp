#pragma once
/// @file The collision check of one tick's commanded motion, the one place a trial decides a
/// collision event, whichever plant moves the arm (plant.hpp): the simulated integrator applies
/// the motion only when it is free; the measured arm of hardware in the loop sends a zero joint
/// velocity in its place.

#include <memory>
#include <optional>
#include <vector>

#include "telos/core/trace_sink.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"
#include "telos/models/world/collision_world.hpp"
#include "telos/scenarios/plant.hpp"

namespace telos::scenarios {

/// Checks the motion a joint command makes over one tick (`models::CollisionWorld::check_tick`)
/// against the scene, leaving out the intended goal's object (the one the hand closes around) or,
/// right after a change of intent, the object of the goal just given up while the hand is still
/// inside it. Trace columns: `collision` (1 when this tick's motion was rejected),
/// `collision_a` (the arm body), `collision_b` (the body it would have hit).
class MotionGuard {
 public:
  /// A guard moving with `controller` in `collision`'s scene (the controller outlives it).
  MotionGuard(const models::ResolvedRateController& controller,
              std::shared_ptr<const models::CollisionModel> collision);

  /// The arm after holding `actuation.command` for the tick from `plant.arm`, or nothing when
  /// that motion collides: then `plant.collisions` counts it, `plant.last_collision` records it
  /// and `plant.world` is back at `plant.arm`. Keeps `plant.goal` and `plant.released_object` up
  /// to date with y_t. `to_frames` receives the link frames of the motion's end (the arm
  /// returned, when free). Allocates nothing for a free motion.
  [[nodiscard]] std::optional<models::ArmState> check(const PlantTick& tick,
                                                      const Actuation& actuation, PlantState& plant,
                                                      models::LinkFrames* to_frames) const;

  /// Appends the three collision columns.
  void declare_columns(std::vector<TraceColumn>* columns) const;
  /// Appends the three collision cells of the tick that just ran.
  void record(const PlantTick& tick, const PlantState& plant, TraceRow& row) const;

 private:
  const models::ResolvedRateController& controller_;
  std::shared_ptr<const models::CollisionModel> collision_;
};

}  // namespace telos::scenarios
