// The conformance suite every (operator, interface) pair must pass: run on both interfaces and
// both profiles, with drawn changes of intent, on the kinematic end effector.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "models/operator/kinematic_harness.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"

namespace telos::models {
namespace {

struct Case {
  InterfaceKind interface;
  std::string_view profile;
  OperatorModel model = OperatorModel::kBoltzmann;
};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string s = std::string(interface_kind_name(info.param.interface)) + "_" +
                  std::string(info.param.profile) + "_" +
                  std::string(operator_model_name(info.param.model));
  for (char& c : s) {
    if (c == '-') c = '_';
  }
  return s;
}

class OperatorConformance : public ::testing::TestWithParam<Case> {
 protected:
  OperatorConformance() : op_(make_config()) {}

  SimulatedOperatorConfig make_config() const {
    SimulatedOperatorConfig c;
    c.params = OperatorParams::profile(GetParam().profile, {});
    c.model = GetParam().model;
    c.goals = testing::scene_goals();
    IntentDrawOptions intent;
    intent.change_probability = 0.5;
    intent.nominal_duration_s = 10.0;
    c.intent = intent;
    return c;
  }
  const ControlInterface& interface() const {
    if (GetParam().interface == InterfaceKind::kJoystick) return joystick_;
    return sip_n_puff_;
  }
  testing::TrialRecord run(std::uint64_t seed) const {
    return testing::run_trial(op_, interface(), lines_, testing::scene_start(), seed, kTicks);
  }

  static constexpr std::int64_t kTicks = 1500;  // 15 s
  static constexpr std::uint64_t kSeeds = 8;
  JoystickInterface joystick_;
  SipNPuffInterface sip_n_puff_;
  StraightLineProvider lines_;
  SimulatedOperator op_;
};

TEST_P(OperatorConformance, RawSignalsStayWithinDeviceRanges) {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const auto rec = run(seed);
    for (const DeviceSignal& s : rec.signals) {
      for (const double a : s.axes) {
        ASSERT_TRUE(std::isfinite(a) && a >= -1.0 && a <= 1.0) << a;
      }
      ASSERT_TRUE(std::isfinite(s.pressure) && s.pressure >= -1.0 && s.pressure <= 1.0);
      if (GetParam().interface == InterfaceKind::kSipNPuff) {
        ASSERT_EQ(s.axes, (std::array<double, 3>{}));
        ASSERT_FALSE(s.button);
      } else {
        ASSERT_EQ(s.pressure, 0.0);
      }
    }
  }
}

TEST_P(OperatorConformance, EveryTwistLiesInTheActiveModesSubspace) {
  const InterfaceSpeeds& speeds = interface().speeds();
  std::int64_t moving = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const auto rec = run(seed);
    for (const InterfaceOutput& u : rec.outputs) {
      ASSERT_EQ(project_to_mode(u.twist, u.mode), u.twist) << control_mode_name(u.mode);
      if (u.mode != ControlMode::kFinger) {
        ASSERT_EQ(u.gripper_rate, 0.0);
      }
      for (int i = 0; i < 3; ++i) ASSERT_LE(std::abs(u.twist[i]), speeds.max_linear + 1e-12);
      for (int i = 3; i < 6; ++i) ASSERT_LE(std::abs(u.twist[i]), speeds.max_angular + 1e-12);
      moving += u.twist.isZero(0.0) ? 0 : 1;
    }
  }
  EXPECT_GT(moving, 0);  // the suite saw real commands, not only idle ticks
}

TEST_P(OperatorConformance, SwitchCountEqualsTheNumberOfModeChanges) {
  std::int64_t all_changes = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const auto rec = run(seed);
    ControlMode previous = interface().modes()[0];
    std::int64_t changes = 0;
    std::int64_t events = 0;
    for (const InterfaceOutput& u : rec.outputs) {
      changes += u.mode != previous ? 1 : 0;
      events += u.mode_switched ? 1 : 0;
      ASSERT_EQ(u.mode_switched, u.mode != previous);
      previous = u.mode;
    }
    EXPECT_EQ(rec.mode_switches, changes) << "seed " << seed;
    EXPECT_EQ(events, changes);
    all_changes += changes;
  }
  // The suite saw switches (a slow, hesitant operator may not reach a goal's wrist phase in
  // every 15 s trial).
  EXPECT_GT(all_changes, 0);
}

TEST_P(OperatorConformance, SameSeedGivesTheSameRawSignalsAndAnotherSeedDoesNot) {
  const auto a = run(3);
  const auto b = run(3);
  const auto c = run(4);
  EXPECT_EQ(a.signals, b.signals);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_NE(a.signals, c.signals);
}

TEST_P(OperatorConformance, ACopiedStateReplaysTheRestOfTheTrial) {
  RandomStream rng = RandomStream::derive(9, "operator", 0);
  TeleopState state = make_teleop_state(op_, interface(), rng);
  testing::KinematicArm arm{testing::scene_start(), 0.0};
  auto tick = [&](std::int64_t t, TeleopState* st, RandomStream* r, testing::KinematicArm* a) {
    OperatorInput in;
    in.tick = t;
    in.ee_pose = a->pose;
    in.gripper_closure = a->gripper_closure;
    const auto out = teleop_step(op_, interface(), lines_, in, st, *r);
    a->integrate(out.interface, 0.01);
    return out.op.signal;
  };
  for (std::int64_t t = 0; t < 300; ++t) (void)tick(t, &state, &rng, &arm);
  TeleopState copy = state;
  RandomStream rng_copy = rng;
  testing::KinematicArm arm_copy = arm;
  for (std::int64_t t = 300; t < 600; ++t) {
    ASSERT_EQ(tick(t, &state, &rng, &arm), tick(t, &copy, &rng_copy, &arm_copy)) << t;
  }
}

TEST_P(OperatorConformance, LabelsFollowTheIntentSchedule) {
  RandomStream rng = RandomStream::derive(1, "operator", 0);
  const OperatorState fresh = op_.initial_state(rng);
  const auto rec = run(1);
  for (std::size_t t = 0; t < rec.labels.size(); ++t) {
    ASSERT_EQ(rec.labels[t], fresh.schedule.goal_at(static_cast<std::int64_t>(t)));
  }
}

std::vector<Case> all_cases() {
  std::vector<Case> out;
  for (const OperatorModel model :
       {OperatorModel::kBoltzmann, OperatorModel::kSubmovement, OperatorModel::kCorrelated}) {
    for (const InterfaceKind interface : {InterfaceKind::kJoystick, InterfaceKind::kSipNPuff}) {
      for (const std::string_view profile : {"novice", "end-user", "calibrated-gamepad"}) {
        out.push_back({interface, profile, model});
      }
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllModelsInterfacesAndProfiles, OperatorConformance,
                         ::testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace telos::models
