// Hand-worked logs of a few steps through each estimator. Every expected number is derived in
// the comments from docs/model.md's formulas; the literals are those expressions in double.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "telos/models/inference/estimator_bank.hpp"

namespace telos::models {
namespace {

constexpr double kPi = std::numbers::pi;

Goal goal(const char* name, double x, double y, double z) {
  Goal g;
  g.name = name;
  g.pose.position = Vec3(x, y, z);
  return g;
}

Twist linear(double x, double y, double z) {
  Twist t = Twist::Zero();
  t.head<3>() = Vec3(x, y, z);
  return t;
}

struct Row {
  double t;
  Vec3 p;
  Twist u_h;
  std::vector<Twist> u_r;
};

// Runs the bank over `rows` and returns the belief of each estimator after each row.
std::vector<BankState> run(const InferenceConfig& config, const std::vector<Goal>& goals,
                           const std::vector<Row>& rows, ControlMode mode) {
  const EstimatorBank bank(config);
  BankState state = bank.make_state(goals.size());
  std::vector<BankState> out;
  for (const Row& r : rows) {
    InferenceInput in;
    in.time_s = r.t;
    in.end_effector.position = r.p;
    in.user_twist = r.u_h;
    in.mode = mode;
    in.autonomy_twists = r.u_r;
    in.goals = goals;
    bank.step(in, &state);
    out.push_back(state);
  }
  return out;
}

// Two goals on the x axis: A = (0.6, 0, 0), B = (−0.4, 0, 0). The end effector moves from the
// origin to (0.1, 0, 0) and (0.2, 0, 0), so the distances (d_A, d_B) are (0.6, 0.4),
// (0.5, 0.5), (0.4, 0.6). u_r(A) = +x, u_r(B) = −x; the user pushes +x, then +y, then nothing.
class TwoGoalLog : public ::testing::Test {
 protected:
  void SetUp() override {
    config_.memory_cost_scale = 5.0;  // λ = 5 per metre keeps the memory numbers readable
    goals_ = {goal("A", 0.6, 0, 0), goal("B", -0.4, 0, 0)};
    const std::vector<Twist> ur = {linear(1, 0, 0), linear(-1, 0, 0)};
    rows_ = {{0.0, Vec3(0, 0, 0), linear(1, 0, 0), ur},
             {0.1, Vec3(0.1, 0, 0), linear(0, 1, 0), ur},
             {0.2, Vec3(0.2, 0, 0), Twist::Zero(), ur}};
    states_ = run(config_, goals_, rows_, ControlMode::kTranslation);
  }
  double p(std::size_t step, EstimatorKind k, std::size_t g) const {
    return states_[step].belief(k).probability(g);
  }
  InferenceConfig config_;
  std::vector<Goal> goals_;
  std::vector<Row> rows_;
  std::vector<BankState> states_;
};

TEST_F(TwoGoalLog, Amnesic) {
  // c = 1 − d/D with D = 1: (0.4, 0.6), (0.5, 0.5), (0.6, 0.4); already summing to 1.
  EXPECT_NEAR(p(0, EstimatorKind::kAmnesic, 0), 0.4, 1e-15);
  EXPECT_EQ(states_[0].map(EstimatorKind::kAmnesic), 1u);
  EXPECT_NEAR(states_[0].confidence(EstimatorKind::kAmnesic), 0.2, 1e-15);
  // A tie goes to the lower index, with confidence 0.
  EXPECT_EQ(states_[1].map(EstimatorKind::kAmnesic), 0u);
  EXPECT_EQ(states_[1].confidence(EstimatorKind::kAmnesic), 0.0);
  EXPECT_NEAR(p(2, EstimatorKind::kAmnesic, 0), 0.6, 1e-15);
}

TEST_F(TwoGoalLog, Memory) {
  // log score(g) ≐ λ (|p_s − p_g| − |p_t − p_g|) + log ½. Step 0: 0 for both: uniform.
  EXPECT_NEAR(p(0, EstimatorKind::kMemory, 0), 0.5, 1e-15);
  // Step 1: λ (0.6 − 0.5, 0.4 − 0.5) = (0.5, −0.5): b(A) = 1/(1 + e^−1) = 0.7310585786300049.
  EXPECT_NEAR(p(1, EstimatorKind::kMemory, 0), 0.7310585786300049, 1e-14);
  // Step 2: λ (0.2, −0.2) = (1, −1): b(A) = 1/(1 + e^−2) = 0.8807970779778823.
  EXPECT_NEAR(p(2, EstimatorKind::kMemory, 0), 0.8807970779778823, 1e-14);
  EXPECT_NEAR(states_[2][EstimatorKind::kMemory].memory.path_length, 0.2, 1e-15);
}

TEST_F(TwoGoalLog, Rbii1) {
  // κ = 2. Step 0, no transition: b ∝ ½ (e^−1.2, e^−0.8): b(A) = 1/(1 + e^0.4) = 0.4013123398875.
  EXPECT_NEAR(p(0, EstimatorKind::kRbii1, 0), 0.401312339887548, 1e-14);
  // Step 1: n = 2, Δ = 0.1: b̄ = 0.8 b + 0.1, so b̄(A) = 0.8 · 0.401312… + 0.1 = 0.42104987191;
  // the likelihoods e^−1 are equal, so b(A) = b̄(A).
  EXPECT_NEAR(p(1, EstimatorKind::kRbii1, 0), 0.4210498719100384, 1e-14);
  // Step 2: b̄(A) = 0.8 · 0.421049… + 0.1 = 0.436839897528; b(A) ∝ b̄(A) e^−0.8,
  // b(B) ∝ (1 − b̄(A)) e^−1.2: b(A) = 0.5364359978247419.
  EXPECT_NEAR(p(2, EstimatorKind::kRbii1, 0), 0.5364359978247419, 1e-14);
  EXPECT_EQ(states_[2].map(EstimatorKind::kRbii1), 0u);
  EXPECT_NEAR(states_[2].confidence(EstimatorKind::kRbii1), 2 * 0.5364359978247419 - 1, 1e-14);
}

TEST_F(TwoGoalLog, Rbii2) {
  // β = 1, W = 2 s. Step 0: angles a = (0, π); ā = a. l = (−1.2 − 0, −0.8 − π) + log ½:
  // b(A) = 1/(1 + e^(0.4 − π)) = 0.9394367746653769.
  EXPECT_NEAR(p(0, EstimatorKind::kRbii2, 0), 0.9394367746653769, 1e-11);
  // Step 1: u_h = +y is orthogonal to both: a = (π/2, π/2); ā = (π/4, 3π/4). Proximity equal.
  // b̄(A) = 0.8 · 0.93943… + 0.1; b(A) ∝ b̄(A) e^(−π/4), b(B) ∝ (1 − b̄(A)) e^(−3π/4):
  // 0.9650277427802469.
  EXPECT_NEAR(p(1, EstimatorKind::kRbii2, 0), 0.9650277427802469, 1e-11);
  // Step 2: no command, no new sample; the window still averages the two: ā = (π/4, 3π/4).
  // b(A) ∝ b̄(A) e^(−0.8 − π/4), b(B) ∝ (1 − b̄(A)) e^(−1.2 − 3π/4): 0.9799594671576465.
  EXPECT_NEAR(p(2, EstimatorKind::kRbii2, 0), 0.9799594671576465, 1e-11);
  EXPECT_FALSE(states_[2].features.action_valid);
}

// The same log with idle rows as no evidence (w = 0) and, in the second run, a transition clock
// that stops while the user does not command (s = 0). Steps 0 and 1 carry a command and are as
// above; only step 2, the idle one, changes.
TEST_F(TwoGoalLog, Rbii2IdleRowsAsNoEvidence) {
  InferenceConfig c = config_;
  c.idle_action_weight = 0.0;
  const auto w0 = run(c, goals_, rows_, ControlMode::kTranslation);
  EXPECT_EQ(w0[1].belief(EstimatorKind::kRbii2).probability(0), p(1, EstimatorKind::kRbii2, 0));
  // Step 2: b̄(A) = 0.8 · 0.9650277427802469 + 0.1 = 0.8720221942241976; proximity only:
  // b(A) ∝ b̄(A) e^−0.8, b(B) ∝ (1 − b̄(A)) e^−1.2: 0.910435010646466.
  EXPECT_NEAR(w0[2].belief(EstimatorKind::kRbii2).probability(0), 0.910435010646466, 1e-12);
  // Step 2 with s = 0 as well: no transition, b̄(A) = 0.9650277427802469: 0.976283957206698.
  c.idle_switch_scale = 0.0;
  const auto s0 = run(c, goals_, rows_, ControlMode::kTranslation);
  EXPECT_NEAR(s0[2].belief(EstimatorKind::kRbii2).probability(0), 0.976283957206698, 1e-12);
  // RBII-1 has no action source; its clock stops all the same: b̄(A) = 0.4210498719100384,
  // b(A) ∝ b̄(A) e^−0.8, b(B) ∝ (1 − b̄(A)) e^−1.2: 0.5203724519898426.
  EXPECT_NEAR(s0[2].belief(EstimatorKind::kRbii1).probability(0), 0.5203724519898426, 1e-12);
  // A half weight halves the stale window's log-likelihood: −½ (π/4, 3π/4) on top of proximity.
  c = config_;
  c.idle_action_weight = 0.5;
  const auto half = run(c, goals_, rows_, ControlMode::kTranslation);
  const double bar = 0.8720221942241976;
  const double a = bar * std::exp(-0.8 - kPi / 8);
  const double b = (1 - bar) * std::exp(-1.2 - 3 * kPi / 8);
  EXPECT_NEAR(half[2].belief(EstimatorKind::kRbii2).probability(0), a / (a + b), 1e-12);
}

// Three goals: A = (0.3, 0, 0), B = (−0.3, 0, 0), C = (0, 0.4, 0); the end effector goes from
// the origin along +x: distances (0.3, 0.3, 0.4), (0.2, 0.4, √0.17), (0.1, 0.5, √0.2).
// Δ = 0.3 (n = 3: b̄ = a b + c with c = Δ/2 = 0.15, a = 1 − 1.5 Δ = 0.55), W = 0.15 s so the
// first action sample leaves the window at step 2. The user pushes +x in translation mode;
// u_r(A) = +x, u_r(B) = −x, u_r(C) = +y: angles (0, π, π/2) at steps 0 and 1; at step 2 the
// user rotates only (no translation: no sample in translation mode).
class ThreeGoalLog : public ::testing::Test {
 protected:
  void SetUp() override {
    config_.delta = 0.3;
    config_.window_s = 0.15;
    config_.memory_cost_scale = 10.0;
    goals_ = {goal("A", 0.3, 0, 0), goal("B", -0.3, 0, 0), goal("C", 0, 0.4, 0)};
    const std::vector<Twist> ur = {linear(1, 0, 0), linear(-1, 0, 0), linear(0, 1, 0)};
    Twist rotate = Twist::Zero();
    rotate[5] = 0.3;
    rows_ = {{0.0, Vec3(0, 0, 0), linear(0.1, 0, 0), ur},
             {0.1, Vec3(0.1, 0, 0), linear(0.1, 0, 0), ur},
             {0.2, Vec3(0.2, 0, 0), rotate, ur}};
    states_ = run(config_, goals_, rows_, ControlMode::kTranslation);
  }
  double p(std::size_t step, EstimatorKind k, std::size_t g) const {
    return states_[step].belief(k).probability(g);
  }
  InferenceConfig config_;
  std::vector<Goal> goals_;
  std::vector<Row> rows_;
  std::vector<BankState> states_;
};

TEST_F(ThreeGoalLog, Amnesic) {
  // Step 2: c = (0.9, 0.5, 1 − √0.2) sums to 2.4 − √0.2; s(A) = 0.9 / (2.4 − √0.2).
  const double s = 2.4 - std::sqrt(0.2);
  EXPECT_NEAR(p(2, EstimatorKind::kAmnesic, 0), 0.9 / s, 1e-15);
  EXPECT_NEAR(p(2, EstimatorKind::kAmnesic, 2), (1 - std::sqrt(0.2)) / s, 1e-15);
  // Confidence: (0.9 − (1 − √0.2)) / s = (√0.2 − 0.1) / s.
  EXPECT_NEAR(states_[2].confidence(EstimatorKind::kAmnesic), (std::sqrt(0.2) - 0.1) / s, 1e-15);
}

TEST_F(ThreeGoalLog, Memory) {
  // λ = 10. Step 2: λ (d_s − d_t) = (2, −2, 10 (0.4 − √0.2)); b ∝ e^that (uniform prior).
  const double zc = 10 * (0.4 - std::sqrt(0.2));
  const double z = std::exp(2.0) + std::exp(-2.0) + std::exp(zc);
  EXPECT_NEAR(p(2, EstimatorKind::kMemory, 0), std::exp(2.0) / z, 1e-14);
  EXPECT_NEAR(p(2, EstimatorKind::kMemory, 2), std::exp(zc) / z, 1e-14);
}

TEST_F(ThreeGoalLog, Rbii1) {
  // Step 0: b ∝ (e^−0.6, e^−0.6, e^−0.8).
  const double z0 = 2 * std::exp(-0.6) + std::exp(-0.8);
  const double b0a = std::exp(-0.6) / z0;
  const double b0c = std::exp(-0.8) / z0;
  EXPECT_NEAR(p(0, EstimatorKind::kRbii1, 0), b0a, 1e-15);
  // Step 1: b̄ = 0.55 b + 0.15, then × (e^−0.4, e^−0.8, e^(−2√0.17)).
  const double a1 = (0.55 * b0a + 0.15) * std::exp(-0.4);
  const double b1 = (0.55 * b0a + 0.15) * std::exp(-0.8);
  const double c1 = (0.55 * b0c + 0.15) * std::exp(-2 * std::sqrt(0.17));
  const double z1 = a1 + b1 + c1;
  EXPECT_NEAR(p(1, EstimatorKind::kRbii1, 0), a1 / z1, 1e-14);
  EXPECT_NEAR(p(1, EstimatorKind::kRbii1, 2), c1 / z1, 1e-14);
}

TEST_F(ThreeGoalLog, Rbii2WindowDropsOldSamples) {
  // Proximity as in Rbii1. Action: step 0 ā = (0, π, π/2); step 1 ā is the mean of two equal
  // samples, the same. Step 2 has no sample (rotation in translation mode) and the step-0
  // sample is 0.2 s old (>= W = 0.15 s): ā is the step-1 sample alone, still (0, π, π/2).
  // So each step multiplies by e^−(0, π, π/2) on top of proximity.
  const double z0 = std::exp(-0.6) + std::exp(-0.6 - kPi) + std::exp(-0.8 - kPi / 2);
  const double b0 = std::exp(-0.6) / z0;
  const double b0b = std::exp(-0.6 - kPi) / z0;
  const double b0c = std::exp(-0.8 - kPi / 2) / z0;
  EXPECT_NEAR(p(0, EstimatorKind::kRbii2, 0), b0, 1e-11);
  const double a1 = (0.55 * b0 + 0.15) * std::exp(-0.4);
  const double bb1 = (0.55 * b0b + 0.15) * std::exp(-0.8 - kPi);
  const double c1 = (0.55 * b0c + 0.15) * std::exp(-2 * std::sqrt(0.17) - kPi / 2);
  const double z1 = a1 + bb1 + c1;
  EXPECT_NEAR(p(1, EstimatorKind::kRbii2, 0), a1 / z1, 1e-11);
  EXPECT_EQ(states_[2][EstimatorKind::kRbii2].sources[1].window.count(), 1u);
  const double a2 = (0.55 * a1 / z1 + 0.15) * std::exp(-0.2);
  const double bb2 = (0.55 * bb1 / z1 + 0.15) * std::exp(-1.0 - kPi);
  const double c2 = (0.55 * c1 / z1 + 0.15) * std::exp(-2 * std::sqrt(0.2) - kPi / 2);
  EXPECT_NEAR(p(2, EstimatorKind::kRbii2, 0), a2 / (a2 + bb2 + c2), 1e-11);
}

}  // namespace
}  // namespace telos::models
