#include "telos/hardware/mico_plant.hpp"

namespace telos::hardware {
namespace {

Joints to_joints(const JointArray& a) { return Eigen::Map<const Joints>(a.data()); }
JointArray to_array(const Joints& j) {
  JointArray a{};
  Eigen::Map<Joints>(a.data()) = j;
  return a;
}

}  // namespace

std::optional<JointArray> MicoPlant::resolve_twist(const JointArray& q, const JointArray& twist,
                                                   double dt_s) const {
  models::ArmState state;
  state.q = to_joints(q);
  models::ArmCommand command;
  command.twist = Eigen::Map<const Twist>(twist.data());
  return to_array(controller_.command(state, command, dt_s).qdot);
}

PlantStep MicoPlant::step(const JointArray& q, double gripper, const JointArray& qd,
                          double gripper_rate, double dt_s) const {
  models::ArmState state;
  state.q = to_joints(q);
  state.gripper = gripper;
  const models::JointCommand limited = controller_.limit(state, to_joints(qd), gripper_rate, dt_s);
  const models::ArmState next = controller_.integrate(state, limited, dt_s);
  PlantStep out;
  out.q = to_array(next.q);
  out.qd = to_array(limited.qdot);
  out.gripper = next.gripper;
  out.at_joint_limit = limited.stopped_at_limit;
  return out;
}

}  // namespace telos::hardware
