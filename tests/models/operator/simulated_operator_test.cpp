// SimulatedOperator construction checks, and effects of single noise sources.
#include "telos/models/operator/simulated_operator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <optional>

#include "models/operator/kinematic_harness.hpp"
#include "telos/core/same_bits.hpp"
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

// The operator keeps its last look-ahead while the pose it sees and its progress keep their bits:
// after every tick of closed-loop trials (Sip-N-Puff pulses and mode switches leave the arm
// still for many ticks) the kept answer is, bit for bit, the reference's answer to the kept
// query, and it was reused at least once.
TEST(SimulatedOperator, AKeptLookAheadIsTheReferencesAnswerToItsQuery) {
  auto config = base_config();
  config.params = OperatorParams::end_user();
  const SimulatedOperator op(config);
  const SipNPuffInterface snp;
  const StraightLineProvider lines;
  const auto same = [](const ReferenceTarget& a, const ReferenceTarget& b) {
    return same_bits(a.pose, b.pose) && same_bits(a.progress_m, b.progress_m) &&
           a.at_end == b.at_end;
  };
  int reused = 0;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    RandomStream rng = RandomStream::derive(seed, "operator", 0);
    TeleopState state = make_teleop_state(op, snp, rng);
    testing::KinematicArm arm{testing::scene_start(), 0.0};
    std::optional<LookAheadMemo> last;
    for (std::int64_t tick = 0; tick < 1500; ++tick) {
      OperatorInput in;
      in.tick = tick;
      in.ee_pose = arm.pose;
      in.gripper_closure = arm.gripper_closure;
      const TeleopOutput out = teleop_step(op, snp, lines, in, &state, rng);
      arm.integrate(out.interface, op.clock().dt());
      const auto& memo = state.op.look_ahead;
      if (!memo) continue;
      const ReferenceTarget fresh = state.op.reference->look_ahead(
          memo->position, memo->progress_hint_m, config.params.look_ahead_m);
      ASSERT_TRUE(same(memo->target, fresh)) << "seed " << seed << " tick " << tick;
      if (last && !out.op.replanned && same_bits(last->position, memo->position) &&
          same_bits(last->progress_hint_m, memo->progress_hint_m)) {
        ++reused;
      }
      last = memo;
    }
  }
  EXPECT_GT(reused, 0);
}

}  // namespace
}  // namespace telos::models
