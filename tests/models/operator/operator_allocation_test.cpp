// An operator + interface tick allocates nothing once the reference is planned: this binary
// counts every global operator new.
#include <gtest/gtest.h>

#include "models/operator/kinematic_harness.hpp"
#include "support/counting_new.hpp"
#include "telos/models/operator/device_log_operator.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"

namespace telos::models {
namespace {

long allocations_over_ticks(const ControlInterface& interface,
                            OperatorModel model = OperatorModel::kBoltzmann) {
  SimulatedOperatorConfig config;
  config.params = OperatorParams::end_user();  // every noise source on
  config.params.idle_rate_per_s = 1.0;         // and hesitation
  config.params.one_axis_at_a_time = 1.0;
  config.model = model;
  config.goals = testing::scene_goals();
  IntentDrawOptions intent;
  intent.initial_goal = 1;
  config.intent = intent;
  const SimulatedOperator op(config);
  const StraightLineProvider lines;
  RandomStream rng(17);
  TeleopState state = make_teleop_state(op, interface, rng);
  testing::KinematicArm arm{testing::scene_start(), 0.0};
  OperatorInput in;
  auto step = [&](std::int64_t t) {
    in.tick = t;
    in.ee_pose = arm.pose;
    in.gripper_closure = arm.gripper_closure;
    const auto out = teleop_step(op, interface, lines, in, &state, rng);
    arm.integrate(out.interface, 0.01);
  };
  step(0);  // plans the reference: allowed to allocate
  const long before = telos::test::allocation_count();
  for (std::int64_t t = 1; t < 2000; ++t) step(t);
  return telos::test::allocation_count() - before;
}

TEST(OperatorAllocation, JoystickTicksAllocateNothing) {
  EXPECT_EQ(allocations_over_ticks(JoystickInterface()), 0);
}

TEST(OperatorAllocation, SipNPuffTicksAllocateNothing) {
  EXPECT_EQ(allocations_over_ticks(SipNPuffInterface()), 0);
}

TEST(OperatorAllocation, SubmovementAndCorrelatedTicksAllocateNothing) {
  for (const OperatorModel model : {OperatorModel::kSubmovement, OperatorModel::kCorrelated}) {
    EXPECT_EQ(allocations_over_ticks(JoystickInterface(), model), 0);
    EXPECT_EQ(allocations_over_ticks(SipNPuffInterface(), model), 0);
  }
}

TEST(OperatorAllocation, DeviceLogReplayTicksAllocateNothing) {
  DeviceLog log;
  log.source = "replayed.csv";
  log.labelled = true;
  for (int k = 0; k < 500; ++k) {
    DeviceLogRow row;
    row.t_s = k * 0.004;  // denser than the ticks
    row.signal.axes[0] = (k % 7) / 7.0;
    row.signal.button = k % 40 < 3;
    row.signal.pressure = (k % 5) / 5.0 - 0.4;
    row.goal = k < 250 ? "cup" : "bowl";
    log.rows.push_back(row);
  }
  const std::vector<Goal> goals = testing::scene_goals();
  const DeviceLogOperator op(std::move(log), goals, 0.01, nullptr);
  const StraightLineProvider lines;
  for (const bool joystick : {true, false}) {
    const JoystickInterface stick;
    const SipNPuffInterface sip_n_puff;
    const ControlInterface& interface =
        joystick ? static_cast<const ControlInterface&>(stick) : sip_n_puff;
    RandomStream rng(3);
    TeleopState state = make_teleop_state(op, interface, rng);
    const long before = telos::test::allocation_count();
    for (std::int64_t t = 0; t < 300; ++t) {
      OperatorInput in;
      in.tick = t;
      (void)teleop_step(op, interface, lines, in, &state, rng);
    }
    EXPECT_EQ(telos::test::allocation_count() - before, 0)
        << (joystick ? "joystick" : "sip-n-puff");
  }
}

TEST(OperatorAllocation, TheCounterSeesAReplan) {
  const StraightLineProvider lines;
  const long before = telos::test::allocation_count();
  const auto r = lines.plan({});
  EXPECT_GT(telos::test::allocation_count() - before, 0);
  EXPECT_NE(r.reference, nullptr);
}

}  // namespace
}  // namespace telos::models
