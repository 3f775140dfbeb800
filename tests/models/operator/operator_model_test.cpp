// The statistics each operator model is built to have (docs/operator.md, Operator models):
// the correlated model's direction-error time constant, the submovement model's velocity peaks,
// hesitation's idle fraction and one-axis commands, and the command-log replay.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <vector>

#include "models/operator/kinematic_harness.hpp"
#include "telos/models/inference/teleop_log.hpp"
#include "telos/models/operator/command_log_operator.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/operator_factory.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"

namespace telos::models {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A goal straight ahead (+x) with the start's orientation: a pure translation reach.
std::vector<Goal> straight_goal(double distance_m) {
  Pose g = testing::scene_start();
  g.position.x() += distance_m;
  return {{"ahead", g}};
}

SimulatedOperatorConfig quiet_config(OperatorModel model, double distance_m) {
  SimulatedOperatorConfig c;
  c.params = testing::ideal_params();
  c.params.deadband_position_m = 0.0;
  c.model = model;
  c.goals = straight_goal(distance_m);
  IntentDrawOptions intent;
  intent.initial_goal = 0;
  c.intent = intent;
  return c;
}

// Pearson autocorrelation of `x` at `lag`.
double autocorrelation(const std::vector<double>& x, std::size_t lag) {
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double num = 0.0;
  double den = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    den += (x[i] - mean) * (x[i] - mean);
    if (i + lag < x.size()) num += (x[i] - mean) * (x[i + lag] - mean);
  }
  return num / den;
}

TEST(CorrelatedOperator, DirectionErrorDecorrelatesWithItsTimeConstant) {
  // Far goal, look-ahead beyond it: the wanted direction stays +x, so the lateral axes are the
  // direction error (sin of its components). τ = 0.5 s = 50 ticks; the estimate
  // −lag / ln ρ(lag) at lag τ must be within 15 % of τ over 8 trials of 60 s (seeds 0–7).
  SimulatedOperatorConfig c = quiet_config(OperatorModel::kCorrelated, 20.0);
  c.params.look_ahead_m = 100.0;
  c.params.correlation_time_s = 0.5;
  c.params.direction_error_sd_rad = 0.2;
  const SimulatedOperator op(c);
  const JoystickInterface joystick;
  const StraightLineProvider lines;
  double rho = 0.0;
  double mean_angle = 0.0;
  constexpr int kTrials = 8;
  for (int seed = 0; seed < kTrials; ++seed) {
    const auto rec = testing::run_trial(op, joystick, lines, testing::scene_start(),
                                        static_cast<std::uint64_t>(seed), 6000);
    std::vector<double> lateral;
    for (const InterfaceOutput& u : rec.outputs) {
      const Vec3 v = u.twist.head<3>();
      lateral.push_back(v.y() / v.norm());
      mean_angle += std::acos(std::clamp(v.x() / v.norm(), -1.0, 1.0));
    }
    rho += autocorrelation(lateral, 50) / kTrials;
  }
  mean_angle /= kTrials * 6000.0;
  const double tau_hat = -0.5 / std::log(rho);
  EXPECT_NEAR(tau_hat, 0.5, 0.075) << "rho(tau) = " << rho;
  // The angle to the wanted direction is Rayleigh(σ) for small σ: mean σ √(π / 2) ≈ 0.251.
  EXPECT_NEAR(mean_angle, 0.2 * std::sqrt(std::numbers::pi / 2.0), 0.03);
}

TEST(CorrelatedOperator, ABiasTurnsEveryCommandTheSameWay) {
  SimulatedOperatorConfig c = quiet_config(OperatorModel::kCorrelated, 20.0);
  c.params.look_ahead_m = 100.0;
  c.params.direction_error_sd_rad = 0.0;
  c.params.direction_bias_rad = 0.3;
  const SimulatedOperator op(c);
  const auto rec = testing::run_trial(op, JoystickInterface(), StraightLineProvider(),
                                      testing::scene_start(), 1, 300);
  // A rotation of +0.3 rad about z turns +x toward +y: exactly at the first tick, and within
  // 0.01 rad later, when the pursuit starts correcting the lateral drift the bias causes.
  const Vec3 first = rec.outputs.front().twist.head<3>();
  EXPECT_NEAR(std::atan2(first.y(), first.x()), 0.3, 1e-9);
  for (const InterfaceOutput& u : rec.outputs) {
    const Vec3 v = u.twist.head<3>();
    ASSERT_NEAR(std::atan2(v.y(), v.x()), 0.3, 0.01);
  }
}

// Runs of non-zero speed, and the local maxima within each.
struct SpeedProfile {
  int runs = 0;
  int peaks = 0;
};

SpeedProfile speed_profile(const std::vector<InterfaceOutput>& outputs) {
  SpeedProfile out;
  std::vector<double> speed;
  for (const auto& u : outputs) speed.push_back(u.twist.head<3>().norm());
  for (std::size_t i = 0; i < speed.size(); ++i) {
    const double before = i == 0 ? 0.0 : speed[i - 1];
    const double after = i + 1 < speed.size() ? speed[i + 1] : 0.0;
    if (speed[i] > 0.0 && before == 0.0) ++out.runs;
    if (speed[i] > 0.0 && speed[i] > before && speed[i] >= after) ++out.peaks;
  }
  return out;
}

TEST(SubmovementOperator, AStraightReachHasTheConfiguredNumberOfVelocityPeaks) {
  for (const int count : {1, 2, 3}) {
    SimulatedOperatorConfig c = quiet_config(OperatorModel::kSubmovement, 0.3);
    c.params.look_ahead_m = 1.0;  // aim at the goal, not at a point along the way
    c.params.submovement_count = count;
    c.params.primary_fraction = 0.6;
    c.params.aim_noise_fraction = 0.0;
    c.params.reaction_delay_s = 0.2;
    c.params.submovement_gap_s = 0.3;  // longer than the delay: it sees where the last one ended
    const SimulatedOperator op(c);
    const auto rec = testing::run_trial(op, JoystickInterface(), StraightLineProvider(),
                                        testing::scene_start(), 1, 3000);
    EXPECT_TRUE(rec.completed) << count;
    const SpeedProfile p = speed_profile(rec.outputs);
    EXPECT_EQ(p.runs, count);
    EXPECT_EQ(p.peaks, count);
    if (count == 1) continue;  // a lone submovement is cut short when grasping starts
    // The primary submovement covers the primary fraction. Its duration is
    // base + per_bit · log2(1 + D / ready) unless even the rim (0.15 m/s) all along could not
    // cover D in that time; then 1.2 D / 0.15 s.
    const double d = 0.6 * 0.3;
    const double fitts_s =
        c.params.submovement_base_s + c.params.submovement_per_bit_s * std::log2(1.0 + d / 0.01);
    const double expected_s = std::max(fitts_s, 1.2 * d / 0.15);
    std::size_t first_run = 0;
    for (const auto& u : rec.outputs) {
      if (u.twist.isZero(0.0) && first_run > 0) break;
      first_run += u.twist.isZero(0.0) ? 0 : 1;
    }
    EXPECT_NEAR(static_cast<double>(first_run) * 0.01, expected_s, 0.011) << count;
  }
}

TEST(SubmovementOperator, TheVelocityProfileIsMinimumJerkAndReachesTheRimAtMost) {
  SimulatedOperatorConfig c = quiet_config(OperatorModel::kSubmovement, 0.1);
  c.params.look_ahead_m = 1.0;
  c.params.submovement_count = 1;
  c.params.aim_noise_fraction = 0.0;
  c.params.submovement_base_s = 2.0;
  c.params.submovement_per_bit_s = 0.0;
  const SimulatedOperator op(c);
  auto rec = testing::run_trial(op, JoystickInterface(), StraightLineProvider(),
                                testing::scene_start(), 1, 400);
  // 0.1 m in 2 s: v(s) = 0.1 / 2 · 30 s² (1 − s)², at tick k s = (k + 0.5) / 200.
  for (int k : {10, 50, 100}) {
    const double s = (k + 0.5) / 200.0;
    EXPECT_NEAR(rec.outputs[static_cast<std::size_t>(k)].twist.x(),
                0.05 * 30.0 * s * s * (1 - s) * (1 - s), 1e-9)
        << k;
  }
  // 0.5 m in 2 s would need 0.25 m/s on average, above the stick's 0.15 m/s: stretched to
  // T = 1.2 · 0.5 / 0.15 = 4 s, held at full deflection through the middle, never past it,
  // and still covering the whole distance.
  c.goals = straight_goal(0.5);
  const SimulatedOperator fast(c);
  rec = testing::run_trial(fast, JoystickInterface(), StraightLineProvider(),
                           testing::scene_start(), 1, 800);
  EXPECT_NEAR(rec.outputs[200].twist.x(), 0.15, 1e-12);
  double top = 0.0;
  double covered = 0.0;
  for (std::size_t t = 0; t < 400; ++t) {
    top = std::max(top, rec.outputs[t].twist.x());
    covered += rec.outputs[t].twist.x() * 0.01;
  }
  EXPECT_LE(top, 0.15 + 1e-12);
  EXPECT_GT(covered, 0.49);  // the last millimetres fall to the grasp phase's tolerance
  EXPECT_TRUE(rec.outputs[401].twist.isZero(0.0));
}

TEST(Hesitation, IdleFractionMatchesTheConfiguredRate) {
  // λ = 1 / s, log-normal bouts with median 0.5 s and log-s.d. 0.5: mean m = 0.5 e^{0.125}
  // = 0.5666 s, idle fraction λ m / (1 + λ m) = 0.362. Far goal, no tremor: a zero command is an
  // idle tick. Within 0.04 over 16 trials of 60 s (seeds 0–15), for each model.
  for (const OperatorModel model : {OperatorModel::kBoltzmann, OperatorModel::kCorrelated}) {
    SimulatedOperatorConfig c = quiet_config(model, 20.0);
    c.params.idle_rate_per_s = 1.0;
    c.params.idle_median_s = 0.5;
    c.params.idle_log_sd = 0.5;
    const SimulatedOperator op(c);
    double idle = 0.0;
    double ticks = 0.0;
    for (std::uint64_t seed = 0; seed < 16; ++seed) {
      const auto rec = testing::run_trial(op, JoystickInterface(), StraightLineProvider(),
                                          testing::scene_start(), seed, 6000);
      for (const auto& u : rec.outputs) idle += u.twist.isZero(0.0) ? 1.0 : 0.0;
      ticks += static_cast<double>(rec.outputs.size());
    }
    const double m = 0.5 * std::exp(0.125);
    EXPECT_NEAR(idle / ticks, m / (1.0 + m), 0.04) << operator_model_name(model);
  }
}

TEST(Hesitation, WithoutIdleBoutsAnOperatorDrawsWhatItDidBefore) {
  // The hesitation parameters are inert at their defaults: the same raw signals whatever the
  // bout length, as long as the rate is 0.
  SimulatedOperatorConfig a;
  a.params = OperatorParams::novice();
  a.goals = testing::scene_goals();
  SimulatedOperatorConfig b = a;
  b.params.idle_median_s = 3.0;
  b.params.idle_log_sd = 1.0;
  const auto ra = testing::run_trial(SimulatedOperator(a), JoystickInterface(),
                                     StraightLineProvider(), testing::scene_start(), 5, 800);
  const auto rb = testing::run_trial(SimulatedOperator(b), JoystickInterface(),
                                     StraightLineProvider(), testing::scene_start(), 5, 800);
  EXPECT_EQ(ra.signals, rb.signals);
}

TEST(Hesitation, OneAxisAtATimeMovesAlongOneAxisOnly) {
  SimulatedOperatorConfig c = quiet_config(OperatorModel::kBoltzmann, 0.0);
  Pose g = testing::scene_start();
  g.position += Vec3(0.2, 0.1, -0.05);
  c.goals = {{"diagonal", g}};
  c.params.one_axis_at_a_time = 1.0;
  for (const OperatorModel model : {OperatorModel::kBoltzmann, OperatorModel::kSubmovement}) {
    c.model = model;
    c.params.beta_true = 1e3;  // the wanted direction itself, to the axis
    const SimulatedOperator op(c);
    const auto rec = testing::run_trial(op, JoystickInterface(), StraightLineProvider(),
                                        testing::scene_start(), 2, 4000);
    EXPECT_TRUE(rec.completed) << operator_model_name(model);
    int moving = 0;
    for (const auto& u : rec.outputs) {
      if (u.mode != ControlMode::kTranslation) continue;
      const Vec3 v = u.twist.head<3>();
      const int nonzero = (v.x() != 0.0) + (v.y() != 0.0) + (v.z() != 0.0);
      ASSERT_LE(nonzero, 1) << v.transpose();
      moving += nonzero;
    }
    EXPECT_GT(moving, 100);
  }
}

// Drives the arm itself at `velocity` (m/s) whatever the operator commands, as an assistance
// would, and counts the ticks after the first 0.3 s at which the operator pushed the stick.
int pushes_while_driven(OperatorModel model, double release_angle_rad, const Vec3& velocity) {
  SimulatedOperatorConfig c = quiet_config(model, 20.0);
  c.params.release_angle_rad = release_angle_rad;
  const SimulatedOperator op(c);
  const JoystickInterface joystick;
  const StraightLineProvider lines;
  RandomStream rng = RandomStream::derive(4, "operator", 0);
  TeleopState state = make_teleop_state(op, joystick, rng);
  Pose pose = testing::scene_start();
  int pushes = 0;
  for (std::int64_t tick = 0; tick < 400; ++tick) {
    OperatorInput in;
    in.tick = tick;
    in.ee_pose = pose;
    const TeleopOutput out = teleop_step(op, joystick, lines, in, &state, rng);
    if (tick >= 30 && !out.interface.twist.isZero(0.0)) ++pushes;
    pose.position += velocity * 0.01;
  }
  return pushes;
}

TEST(Hesitation, AnOperatorLetsGoWhileTheArmGoesTheRightWay) {
  // Goal 20 m ahead (+x); full speed 0.15 m/s. Driven toward it at 0.1 m/s (above half full
  // speed, 0° off) the operator with a release angle of 0.3 rad never pushes once it has seen
  // 0.2 s of that motion; driven sideways (90° off), slower than half full speed, or without a
  // release angle, it pushes at every tick.
  for (const OperatorModel model : {OperatorModel::kBoltzmann, OperatorModel::kCorrelated}) {
    const auto name = operator_model_name(model);
    EXPECT_EQ(pushes_while_driven(model, 0.3, Vec3(0.1, 0.0, 0.0)), 0) << name;
    EXPECT_EQ(pushes_while_driven(model, 0.3, Vec3(0.0, 0.1, 0.0)), 370) << name;
    EXPECT_EQ(pushes_while_driven(model, 0.3, Vec3(0.07, 0.0, 0.0)), 370) << name;
    EXPECT_EQ(pushes_while_driven(model, 0.0, Vec3(0.1, 0.0, 0.0)), 370) << name;
  }
  // A submovement once begun is finished, but no new one starts while the arm goes the right way.
  EXPECT_LT(pushes_while_driven(OperatorModel::kSubmovement, 0.3, Vec3(0.1, 0.0, 0.0)),
            pushes_while_driven(OperatorModel::kSubmovement, 0.0, Vec3(0.1, 0.0, 0.0)) / 4);
}

TEST(Hesitation, ASquareGatePushesTheLargestAxisToTheDeflection) {
  // A goal 2 m away along (1, 1, 0): a rational operator (β 1000, gain far past the cap) pushes
  // full deflection. Round gate: both axes at 1/√2, speed 0.15 m/s. Square gate: both at the
  // rim, speed 0.15 √2 m/s.
  SimulatedOperatorConfig c = quiet_config(OperatorModel::kBoltzmann, 0.0);
  Pose g = testing::scene_start();
  g.position += Vec3(std::sqrt(2.0), std::sqrt(2.0), 0.0);
  c.goals = {{"diagonal", g}};
  c.params.beta_true = 1e3;
  for (const double gate : {0.0, 1.0}) {
    c.params.square_gate = gate;
    const auto rec = testing::run_trial(SimulatedOperator(c), JoystickInterface(),
                                        StraightLineProvider(), testing::scene_start(), 1, 50);
    const Vec3 v = rec.outputs[40].twist.head<3>();
    EXPECT_NEAR(v.norm(), gate == 0.0 ? 0.15 : 0.15 * std::sqrt(2.0), 1e-3) << gate;
    EXPECT_NEAR(v.x(), v.y(), 1e-3) << gate;
  }
  c.params.square_gate = 0.5;
  EXPECT_THAT([&] { (void)SimulatedOperator(c); },
              ThrowsMessage<InputError>(HasSubstr("operator.square_gate: expected 0 or 1")));
}

// The share of moving commands at the rim (speed at least full speed, 0.15 m/s), the fastest
// command, and the outputs.
struct RimShare {
  double share = 0.0;
  double top_speed = 0.0;
  std::vector<InterfaceOutput> outputs;
};

RimShare rim_share(OperatorModel model, double rim_push, std::uint64_t seed) {
  // A goal 20 m ahead with a gain so low that the wanted deflection is ~0.13: without rim pushes
  // no command reaches the rim.
  SimulatedOperatorConfig c = quiet_config(model, 20.0);
  c.params.look_ahead_m = 100.0;
  c.params.gain_per_s = 0.001;
  c.params.direction_error_sd_rad = 0.3;
  c.params.beta_true = 10.0;
  c.params.square_gate = 1.0;
  c.params.rim_push = rim_push;
  c.params.rim_gain = 1.1;
  const auto rec = testing::run_trial(SimulatedOperator(c), JoystickInterface(),
                                      StraightLineProvider(), testing::scene_start(), seed, 2000);
  int moving = 0;
  int full = 0;
  double top = 0.0;
  for (const InterfaceOutput& u : rec.outputs) {
    const Vec3 v = u.twist.head<3>();
    if (v.isZero(0.0)) continue;
    ++moving;
    if (v.norm() >= 0.15 - 1e-9) ++full;
    top = std::max(top, v.norm());
  }
  return {moving > 0 ? static_cast<double>(full) / moving : -1.0, top, rec.outputs};
}

TEST(Hesitation, RimPushesMatchTheirConfiguredShare) {
  // Bernoulli(rim_push) per moving command over ~2000 moving ticks (seed 3): the share at full
  // speed is within 0.04 (four binomial s.d. at 0.5) of the configured probability, for each
  // model; 0 keeps every command below the rim and 1 puts every one at it. With rim_gain 1.1 no
  // command is faster than 1.1 × full speed (an axis at 1, the other at most √(1.1² − 1) = 0.46).
  for (const OperatorModel model : {OperatorModel::kBoltzmann, OperatorModel::kCorrelated}) {
    const auto name = operator_model_name(model);
    EXPECT_EQ(rim_share(model, 0.0, 3).share, 0.0) << name;
    for (const double q : {0.3, 0.8}) EXPECT_NEAR(rim_share(model, q, 3).share, q, 0.04) << name;
    const RimShare all = rim_share(model, 1.0, 3);
    EXPECT_EQ(all.share, 1.0) << name;
    EXPECT_LE(all.top_speed, 0.165 + 1e-9) << name;
    EXPECT_GT(all.top_speed, 0.151) << name;
  }
  EXPECT_EQ(rim_share(OperatorModel::kSubmovement, 1.0, 3).share, 1.0);
  SimulatedOperatorConfig c = quiet_config(OperatorModel::kBoltzmann, 20.0);
  c.params.rim_gain = 0.9;
  EXPECT_THAT([&] { (void)SimulatedOperator(c); },
              ThrowsMessage<InputError>(HasSubstr("operator.rim_gain: expected a value in [1")));
}

TEST(Hesitation, RimPushesAreDeterministicAndKeepTheDirection) {
  // Same seed: the same outputs bit for bit; another seed: other outputs. A rim push rescales the
  // command and keeps its direction: the mean angle between the command and the goal's direction
  // (+x) is within 25 % of the one without rim pushes (correlated model, seeds 5).
  const RimShare a = rim_share(OperatorModel::kCorrelated, 0.6, 5);
  const RimShare b = rim_share(OperatorModel::kCorrelated, 0.6, 5);
  const RimShare other = rim_share(OperatorModel::kCorrelated, 0.6, 6);
  ASSERT_EQ(a.outputs.size(), b.outputs.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.outputs.size(); ++i) {
    EXPECT_EQ(a.outputs[i].twist, b.outputs[i].twist) << i;
    differs = differs || a.outputs[i].twist != other.outputs[i].twist;
  }
  EXPECT_TRUE(differs);
  const auto mean_angle = [](const std::vector<InterfaceOutput>& outputs) {
    double sum = 0.0;
    int n = 0;
    for (const InterfaceOutput& u : outputs) {
      const Vec3 v = u.twist.head<3>();
      if (v.isZero(0.0)) continue;
      sum += std::acos(std::clamp(v.x() / v.norm(), -1.0, 1.0));
      ++n;
    }
    return sum / n;
  };
  const double without = mean_angle(rim_share(OperatorModel::kCorrelated, 0.0, 5).outputs);
  EXPECT_GT(without, 0.1);
  EXPECT_NEAR(mean_angle(a.outputs), without, 0.25 * without);
  SimulatedOperatorConfig c = quiet_config(OperatorModel::kBoltzmann, 20.0);
  c.params.rim_push = 1.5;
  EXPECT_THAT([&] { (void)SimulatedOperator(c); },
              ThrowsMessage<InputError>(HasSubstr("operator.rim_push")));
}

TEST(OperatorModelParams, ModelsAreKnownByTheirNames) {
  EXPECT_EQ(parse_operator_model("submovement"), OperatorModel::kSubmovement);
  EXPECT_EQ(parse_operator_model("gaussian"), std::nullopt);
  EXPECT_EQ(operator_model_name(OperatorModel::kCorrelated), "correlated");
}

// A synthetic command log in the `telos infer` format.
std::filesystem::path write_log(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

std::vector<Goal> two_goals() {
  Pose a = testing::scene_start();
  a.position += Vec3(0.3, 0.0, -0.1);
  Pose b = a;
  b.position.y() -= 0.07;
  return {{"g0", a}, {"g1", b}};
}

TEST(CommandLogOperator, ReplaysTheLoggedVelocitiesAtTheirTimes) {
  const auto path = write_log("commands.csv",
                              "t,x,y,z,vx,vy,vz,goal\n"
                              "10.0,0.3,0,0.5,0.03,0,0,g0\n"
                              "10.056,0.3,0,0.5,0.03,-0.02,0,g0\n"
                              "10.2,0.3,0,0.5,0,0,0,g1\n"
                              "10.3,0.3,0,0.5,0.5,0,0.01,g1\n");
  SimulatedOperatorConfig config;
  config.goals = two_goals();
  config.model = OperatorModel::kLog;
  const auto op = make_operator(config, path, InterfaceKind::kJoystick);
  const JoystickInterface joystick;
  RandomStream rng(1);
  TeleopState state = make_teleop_state(*op, joystick, rng);
  std::vector<TeleopOutput> out;
  for (std::int64_t t = 0; t < 35; ++t) {
    OperatorInput in;
    in.tick = t;
    out.push_back(teleop_step(*op, joystick, StraightLineProvider(), in, &state, rng));
  }
  EXPECT_NEAR(out[0].interface.twist.x(), 0.03, 1e-12);
  EXPECT_NEAR(out[4].interface.twist.x(), 0.03, 1e-12);  // 0.056 s rounds to tick 6 (0.06 s)
  EXPECT_EQ(out[5].interface.twist.y(), 0.0);
  EXPECT_NEAR(out[6].interface.twist.y(), -0.02, 1e-12);
  EXPECT_TRUE(out[20].interface.twist.isZero(0.0));
  EXPECT_EQ(out[19].op.intended_goal, 0u);
  EXPECT_EQ(out[20].op.intended_goal, 1u);
  // 0.5 m/s is past the stick's 0.15 m/s: full deflection.
  EXPECT_NEAR(out[30].interface.twist.x(), 0.15, 1e-12);
  EXPECT_NEAR(out[30].interface.twist.z(), 0.01, 1e-12);
  EXPECT_EQ(out[31].op.status, OperatorStatus::kLogEnded);
  EXPECT_TRUE(out[31].interface.twist.isZero(0.0));
}

TEST(CommandLogOperator, RejectsLogsItCannotReplayNamingTheProblem) {
  SimulatedOperatorConfig config;
  config.goals = two_goals();
  config.model = OperatorModel::kLog;
  const auto unlabelled = write_log("unlabelled.csv", "t,x,y,z,vx,vy,vz\n0,0.3,0,0.5,0,0,0\n");
  EXPECT_THAT([&] { (void)make_operator(config, unlabelled, InterfaceKind::kJoystick); },
              ThrowsMessage<InputError>(HasSubstr("unlabelled.csv:1")));
  const auto angular = write_log("angular.csv",
                                 "t,x,y,z,vx,vy,vz,wx,wy,wz,goal\n0,0.3,0,0.5,0,0,0,0,0,0,g0\n"
                                 "0.1,0.3,0,0.5,0,0,0,0.2,0,0,g0\n");
  EXPECT_THAT([&] { (void)make_operator(config, angular, InterfaceKind::kJoystick); },
              ThrowsMessage<InputError>(HasSubstr("angular.csv:3: wx, wy, wz")));
  const auto fine = write_log("fine.csv", "t,x,y,z,vx,vy,vz,goal\n0,0.3,0,0.5,0,0,0,g0\n");
  EXPECT_THAT([&] { (void)make_operator(config, fine, InterfaceKind::kSipNPuff); },
              ThrowsMessage<InputError>(HasSubstr("interface.type: joystick")));
  SimulatedOperatorConfig simulated = config;
  EXPECT_THAT([&] { SimulatedOperator op(simulated); },
              ThrowsMessage<InputError>(HasSubstr("operator.model")));
}

}  // namespace
}  // namespace telos::models
