// One operator + interface step (docs/operator.md: interfaces, simulated operator), closed around a
// kinematic end effector, excluding replanning: the reference is planned once before timing and
// the loop restarts from that snapshot whenever a trial ends.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/simulated_operator.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"
#include "telos/models/operator/task_tolerance.hpp"
#include "telos/models/operator/teleop_step.hpp"

namespace {

using namespace telos;
using namespace telos::models;

Pose make_pose(Vec3 p, Vec3 axis, double angle) {
  Pose out;
  out.position = p;
  out.orientation = Quat(Eigen::AngleAxisd(angle, axis.normalized()));
  return out;
}

void integrate(const InterfaceOutput& u, double dt, Pose* pose, double* closure) {
  pose->position += u.twist.head<3>() * dt;
  const Vec3 w = u.twist.tail<3>() * dt;
  const double angle = w.norm();
  if (angle > 0.0) {
    pose->orientation =
        (Quat(Eigen::AngleAxisd(angle, w / angle)) * pose->orientation).normalized();
  }
  *closure = std::clamp(*closure + u.gripper_rate * dt, 0.0, 1.0);
}

void run(benchmark::State& bench, const ControlInterface& interface, OperatorParams params,
         OperatorModel model = OperatorModel::kBoltzmann) {
  SimulatedOperatorConfig config;
  config.params = params;
  config.model = model;
  config.goals = {{"cup", make_pose(Vec3(0.40, -0.25, 0.15), Vec3(0, 1, 0), 0.5)},
                  {"bowl", make_pose(Vec3(0.45, 0.0, 0.12), Vec3(1, 0, 0), -0.4)},
                  {"can", make_pose(Vec3(0.30, 0.20, 0.18), Vec3(0, 0, 1), 0.7)}};
  IntentDrawOptions intent;
  intent.initial_goal = 0;
  config.intent = intent;
  const SimulatedOperator op(config);
  const StraightLineProvider lines;
  const Pose start = make_pose(Vec3(0.2149, -0.2036, 0.4187), Vec3::UnitZ(), 0.0);

  RandomStream rng(1);
  TeleopState state = make_teleop_state(op, interface, rng);
  OperatorInput in;
  in.ee_pose = start;
  (void)teleop_step(op, interface, lines, in, &state, rng);  // plans the reference
  const TeleopState snapshot = state;
  Pose pose = start;
  double closure = 0.0;
  std::int64_t tick = 1;
  for (auto _ : bench) {
    in.tick = tick++;
    in.ee_pose = pose;
    in.gripper_closure = closure;
    const TeleopOutput out = teleop_step(op, interface, lines, in, &state, rng);
    integrate(out.interface, 0.01, &pose, &closure);
    benchmark::DoNotOptimize(out);
    if (out.op.status == OperatorStatus::kDone || tick > 20000) {
      state = snapshot;
      pose = start;
      closure = 0.0;
      tick = 1;
    }
  }
  bench.SetItemsProcessed(bench.iterations());
}

void BM_JoystickNovice(benchmark::State& s) {
  run(s, JoystickInterface(), OperatorParams::novice());
}
void BM_JoystickEndUser(benchmark::State& s) {
  run(s, JoystickInterface(), OperatorParams::end_user());
}
void BM_SipNPuffNovice(benchmark::State& s) {
  run(s, SipNPuffInterface(), OperatorParams::novice());
}
void BM_SipNPuffEndUser(benchmark::State& s) {
  run(s, SipNPuffInterface(), OperatorParams::end_user());
}
// Every operator model with the calibrated profile (hesitation on).
void BM_JoystickCalibratedBoltzmann(benchmark::State& s) {
  run(s, JoystickInterface(), OperatorParams::calibrated_gamepad(), OperatorModel::kBoltzmann);
}
void BM_JoystickCalibratedSubmovement(benchmark::State& s) {
  run(s, JoystickInterface(), OperatorParams::calibrated_gamepad(), OperatorModel::kSubmovement);
}
void BM_JoystickCalibratedCorrelated(benchmark::State& s) {
  run(s, JoystickInterface(), OperatorParams::calibrated_gamepad(), OperatorModel::kCorrelated);
}
void BM_SipNPuffCalibratedSubmovement(benchmark::State& s) {
  run(s, SipNPuffInterface(), OperatorParams::calibrated_gamepad(), OperatorModel::kSubmovement);
}
void BM_SipNPuffCalibratedCorrelated(benchmark::State& s) {
  run(s, SipNPuffInterface(), OperatorParams::calibrated_gamepad(), OperatorModel::kCorrelated);
}
BENCHMARK(BM_JoystickNovice);
BENCHMARK(BM_JoystickEndUser);
BENCHMARK(BM_SipNPuffNovice);
BENCHMARK(BM_SipNPuffEndUser);
BENCHMARK(BM_JoystickCalibratedBoltzmann);
BENCHMARK(BM_JoystickCalibratedSubmovement);
BENCHMARK(BM_JoystickCalibratedCorrelated);
BENCHMARK(BM_SipNPuffCalibratedSubmovement);
BENCHMARK(BM_SipNPuffCalibratedCorrelated);

}  // namespace
