#include "telos/scenarios/simulated_plant.hpp"

#include <utility>

#include "telos/scenarios/external_arm_plant.hpp"

namespace telos::scenarios {

SimulatedPlant::SimulatedPlant(const models::ResolvedRateController& controller,
                               std::shared_ptr<const models::CollisionModel> collision)
    : controller_(controller), collision_(std::move(collision)) {}

UpdateStatus SimulatedPlant::sense(const PlantTick&, PlantState&) const {
  return UpdateStatus::ok();  // the arm is what the last actuation left
}

UpdateStatus SimulatedPlant::actuate(const PlantTick& tick, const Actuation& actuation,
                                     PlantState& plant) const {
  const models::Scene& scene = collision_->scene();
  if (actuation.true_goal != plant.goal) {
    plant.released_object = scene.goal_object(plant.goal);
    plant.goal = actuation.true_goal;
  }
  const models::ArmState from = plant.arm;
  const models::ArmState to = controller_.integrate(from, actuation.command, tick.dt_s);
  // The object of the intended goal is the one the hand closes around; right after a change of
  // intent the hand may still be inside the previous goal's object, which is left out instead
  // until the hand is clear of it.
  const auto goal_object = scene.goal_object(actuation.true_goal);
  models::MotionCheckOptions options;
  options.request.ignore_object = plant.released_object ? plant.released_object : goal_object;
  const auto event = plant.world.check_tick(from, to, tick.tick, options);
  if (plant.released_object && !event) {
    models::CollisionRequest clear;
    clear.ignore_object = goal_object;
    if (!plant.world.collide(to, clear).in_collision) plant.released_object.reset();
  }
  if (event) {
    ++plant.collisions;
    plant.last_collision = *event;
    plant.world.set_state(from);  // the motion is rejected: the bodies go back with the arm
  } else {
    plant.arm = to;
  }
  return UpdateStatus::ok();
}

void SimulatedPlant::declare_columns(std::vector<TraceColumn>* c) const {
  c->push_back({"collision", "", "1 when this tick's motion was rejected as colliding"});
  c->push_back({"collision_a", "", "the arm body of that collision"});
  c->push_back({"collision_b", "", "the body it would have hit"});
}

void SimulatedPlant::record(const PlantTick& tick, const PlantState& plant, TraceRow& row) const {
  const bool hit = plant.last_collision && plant.last_collision->tick == tick.tick;
  row.add(std::int64_t{hit ? 1 : 0});
  if (hit) {
    row.add(plant.last_collision->pair.name_a);
    row.add(plant.last_collision->pair.name_b);
  } else {
    row.skip(2);
  }
}

std::unique_ptr<const Plant> make_simulated_plant(const PlantParts& parts) {
  return std::make_unique<const SimulatedPlant>(parts.controller, parts.collision);
}

UpdateStatus ExternalArmPlant::sense(const PlantTick&, PlantState&) const {
  return UpdateStatus::ok();  // written from outside before the tick
}

UpdateStatus ExternalArmPlant::actuate(const PlantTick&, const Actuation&, PlantState&) const {
  return UpdateStatus::ok();  // read from outside after the tick
}

std::unique_ptr<const Plant> make_external_arm_plant(const PlantParts&) {
  return std::make_unique<const ExternalArmPlant>();
}

}  // namespace telos::scenarios
