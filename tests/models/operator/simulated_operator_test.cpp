// SimulatedOperator construction checks, and effects of single noise sources.
#include "telos/models/operator/simulated_operator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "models/operator/kinematic_harness.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"

namespace telos::models {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

SimulatedOperatorConfig base_config() {
  SimulatedOperatorConfig c;
  c.goals = testing::scene_goals();
  c.source = "scene.yaml";
  return c;
}

TEST(SimulatedOperator, RejectsBadConfigurationsNamingTheKey) {
  auto config = base_config();
  config.params.beta_true = -2.0;
  EXPECT_THAT([&] { SimulatedOperator op(config); },
              ThrowsMessage<InputError>(HasSubstr("scene.yaml: operator.beta_true")));
  config = base_config();
  config.params.reaction_delay_s = 1.5;  // 150 ticks > the 127 the delay line holds
  EXPECT_THAT([&] { SimulatedOperator op(config); },
              ThrowsMessage<InputError>(HasSubstr("operator.reaction_delay_s: at most 127 ticks")));
  config = base_config();
  config.dt_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { SimulatedOperator op(config); },
              ThrowsMessage<InputError>(HasSubstr("scene.yaml: dt_s")));
  config = base_config();
  config.goals.clear();
  EXPECT_THAT([&] { SimulatedOperator op(config); }, ThrowsMessage<InputError>(HasSubstr("goals")));
  config = base_config();
  config.intent = std::vector<ScriptedIntent>{{0, 0.0}, {5, 1.0}};
  EXPECT_THAT([&] { SimulatedOperator op(config); },
              ThrowsMessage<InputError>(HasSubstr("intent.script[1].goal")));
}

TEST(SimulatedOperator, DrawnIntentsDependOnTheSeedOnlyNotOnNoiseOrInterface) {
  auto a = base_config();
  IntentDrawOptions intent;
  intent.change_probability = 1.0;
  a.intent = intent;
  auto b = a;
  b.params = OperatorParams::end_user();
  const SimulatedOperator op_a(a);
  const SimulatedOperator op_b(b);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    RandomStream ra(seed);
    RandomStream rb(seed);
    const OperatorState state_a = op_a.initial_state(ra);
    const OperatorState state_b = op_b.initial_state(rb);
    const auto sa = state_a.schedule.segments();
    const auto sb = state_b.schedule.segments();
    ASSERT_EQ(sa.size(), 2u);
    ASSERT_EQ(sb.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(sa[i].goal, sb[i].goal);
      EXPECT_EQ(sa[i].start_tick, sb[i].start_tick);
    }
  }
}

TEST(SimulatedOperator, TremorCanPushSoftPuffsPastTheSipNPuffThresholds) {
  auto config = base_config();
  config.params = testing::ideal_params();
  config.params.tremor_sd = 0.12;  // soft level 0.151: the dead band at 0.3 is 1.2 s.d. away
  const SimulatedOperator op(config);
  const SipNPuffInterface snp;
  const StraightLineProvider lines;
  const auto rec = testing::run_trial(op, snp, lines, testing::scene_start(), 3, 3000);
  int dead_band = 0;
  for (const DeviceSignal& s : rec.signals) {
    dead_band += snp.options().classify(s.pressure) == PressureLevel::kDeadBand ? 1 : 0;
  }
  EXPECT_GT(dead_band, 0);
}

TEST(SimulatedOperator, ReactsToWhatItSawOneReactionDelayAgo) {
  // The end effector sits at P1, 0.2 m short of goal 0 along x, for ticks 0–49 and at P2, 0.2 m
  // past it, from tick 50 on (both with the goal's orientation). On the Sip-N-Puff's first mode
  // (forward-back) a rational operator puffs (+vx) while it sees P1 and sips (−vx) once it sees
  // P2: at tick 50 + τ / dt.
  const SipNPuffInterface snp;
  const StraightLineProvider lines;
  const Pose goal = testing::scene_goals()[0].pose;
  Pose p1 = goal;
  p1.position.x() -= 0.2;
  Pose p2 = goal;
  p2.position.x() += 0.2;
  auto first_sip = [&](double delay_s) {
    auto config = base_config();
    config.params = testing::ideal_params();
    config.params.reaction_delay_s = delay_s;
    IntentDrawOptions intent;
    intent.initial_goal = 0;
    config.intent = intent;
    const SimulatedOperator op(config);
    RandomStream rng(2);
    TeleopState state = make_teleop_state(op, snp, rng);
    for (std::int64_t t = 0; t < 200; ++t) {
      OperatorInput in;
      in.tick = t;
      in.ee_pose = t < 50 ? p1 : p2;
      const auto out = teleop_step(op, snp, lines, in, &state, rng);
      if (out.interface.twist[0] < 0.0) return t;
      EXPECT_EQ(out.interface.twist[0], 0.15) << t;  // puffing forward until then
    }
    return std::int64_t{-1};
  };
  EXPECT_EQ(first_sip(0.0), 50);
  EXPECT_EQ(first_sip(0.2), 70);
  EXPECT_EQ(first_sip(0.5), 100);
}

}  // namespace
}  // namespace telos::models
