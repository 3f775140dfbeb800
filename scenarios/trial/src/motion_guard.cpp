#include "telos/scenarios/motion_guard.hpp"

#include <utility>

#include "telos/core/same_bits.hpp"

namespace telos::scenarios {

MotionGuard::MotionGuard(const models::ResolvedRateController& controller,
                         std::shared_ptr<const models::CollisionModel> collision)
    : controller_(controller), collision_(std::move(collision)) {}

std::optional<models::ArmState> MotionGuard::check(const PlantTick& tick,
                                                   const Actuation& actuation, PlantState& plant,
                                                   models::LinkFrames* to_frames) const {
  const models::Scene& scene = collision_->scene();
  if (actuation.true_goal != plant.goal) {
    plant.released_object = scene.goal_object(plant.goal);
    plant.goal = actuation.true_goal;
  }
  const models::ArmState from = plant.arm;
  const models::ArmState to = controller_.integrate(from, actuation.command, tick.dt_s);
  // The frames of `to`, computed once: the check needs them near the scene, the arm after a free
  // motion always. An arm that holds still (the same joint bits) keeps the frames it has.
  if (same_bits(to.q, from.q)) {
    *to_frames = plant.arm_frames;
  } else {
    controller_.kinematics().link_frames(to.q, to_frames);
  }
  const auto goal_object = scene.goal_object(actuation.true_goal);
  models::MotionCheckOptions options;
  options.request.ignore_object = plant.released_object ? plant.released_object : goal_object;
  options.to_frames = to_frames;
  const auto event = plant.world.check_tick(from, to, tick.tick, options);
  if (plant.released_object && !event) {
    models::CollisionRequest clear;
    clear.ignore_object = goal_object;
    plant.world.set_state(to, *to_frames);
    if (!plant.world.collide(clear).in_collision) plant.released_object.reset();
  }
  if (!event) return to;
  ++plant.collisions;
  plant.last_collision = *event;
  // The motion is rejected: the bodies go back with the arm.
  plant.world.set_state(from, plant.arm_frames);
  return std::nullopt;
}

void MotionGuard::declare_columns(std::vector<TraceColumn>* c) const {
  c->push_back({"collision", "", "1 when this tick's motion was rejected as colliding"});
  c->push_back({"collision_a", "", "the arm body of that collision"});
  c->push_back({"collision_b", "", "the body it would have hit"});
}

void MotionGuard::record(const PlantTick& tick, const PlantState& plant, TraceRow& row) const {
  const bool hit = plant.last_collision && plant.last_collision->tick == tick.tick;
  row.add(std::int64_t{hit ? 1 : 0});
  if (hit) {
    row.add(plant.last_collision->pair.name_a);
    row.add(plant.last_collision->pair.name_b);
  } else {
    row.skip(2);
  }
}

}  // namespace telos::scenarios
