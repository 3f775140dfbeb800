#include "telos/models/inference/inference_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "telos/core/input_error.hpp"

namespace telos::models {
namespace {

std::string problem_of(const InferenceConfig& c, std::size_t n) {
  const auto p = c.find_problem(n);
  return p ? p->message : "";
}

TEST(InferenceConfig, DefaultsAreSpecs) {
  const InferenceConfig c;
  EXPECT_EQ(c.delta, 0.1);
  EXPECT_EQ(c.beta, 1.0);
  EXPECT_EQ(c.kappa, 2.0);
  EXPECT_EQ(c.max_distance, 1.0);
  EXPECT_EQ(c.window_s, 2.0);
  EXPECT_EQ(c.memory_cost_scale, 100.0);
  EXPECT_EQ(c.delta1, 0.3);
  EXPECT_EQ(c.delta2, 0.9);
  EXPECT_EQ(c.delta3, 0.7);
  EXPECT_EQ(c.rate_hz, 10.0);
  EXPECT_EQ(c.subspace, ActionSubspace::kActiveMode);
  EXPECT_EQ(problem_of(c, 1), "inference.delta: expected a value in [0, 0] for 1 goal, got 0.1");
  EXPECT_EQ(problem_of(c, 2), "");
}

TEST(InferenceConfig, EachOutOfRangeParameterIsNamed) {
  InferenceConfig c;
  c.delta = 0.7;
  EXPECT_EQ(problem_of(c, 3),
            "inference.delta: expected a value in [0, 0.666667] for 3 goals, got 0.7");
  EXPECT_EQ(problem_of(c, 4), "");
  c = {};
  c.beta = -0.5;
  EXPECT_EQ(problem_of(c, 3), "inference.beta: expected a finite value >= 0, got -0.5");
  c = {};
  c.kappa = std::numeric_limits<double>::infinity();
  EXPECT_EQ(problem_of(c, 3), "inference.kappa: expected a finite value >= 0 (1/m), got inf");
  c = {};
  c.max_distance = 0.0;
  EXPECT_EQ(problem_of(c, 3), "inference.max_distance: expected a finite distance > 0 (m), got 0");
  c = {};
  c.window_s = std::nan("");
  EXPECT_EQ(problem_of(c, 3), "inference.window_s: expected a finite time > 0 (s), got nan");
  c = {};
  c.memory_cost_scale = -1;
  EXPECT_EQ(c.find_problem(3)->key, "inference.memory_cost_scale");
  c = {};
  c.progress_beta = -2.0;
  EXPECT_EQ(problem_of(c, 3), "inference.progress_beta: expected a finite value >= 0 (s/m), got -2");
  c = {};
  c.delta2 = 0.3;
  EXPECT_EQ(problem_of(c, 3),
            "inference.delta2: expected a value in (delta1, 1] = (0.3, 1], got 0.3");
  c = {};
  c.delta1 = 1.0;
  EXPECT_EQ(problem_of(c, 3), "inference.delta1: expected a value in [0, 1), got 1");
  c = {};
  c.delta3 = 1.5;
  EXPECT_EQ(problem_of(c, 3), "inference.delta3: expected a value in [0, 1], got 1.5");
  c = {};
  c.rate_hz = 0;
  EXPECT_EQ(problem_of(c, 3), "inference.rate_hz: expected a finite rate > 0 (Hz), got 0");
  c = {};
  c.prior = {1, 2};
  EXPECT_EQ(problem_of(c, 3), "inference.prior: expected 3 weights (one per goal), got 2");
  c.prior = {1, 0, 2};
  EXPECT_EQ(problem_of(c, 3), "inference.prior[1]: expected a finite weight > 0, got 0");
  EXPECT_THROW(c.validate(3), InputError);
}

TEST(InferenceConfig, PriorIsNormalisedInLogSpace) {
  InferenceConfig c;
  c.prior = {1, 3};
  std::vector<double> l(2);
  log_prior(c, l);
  EXPECT_NEAR(std::exp(l[0]), 0.25, 1e-15);
  EXPECT_NEAR(std::exp(l[1]), 0.75, 1e-15);
  c.prior.clear();
  log_prior(c, l);
  EXPECT_EQ(l[0], std::log(0.5));
}

// Weights whose sum overflows a double still normalise: 1e308 three times is uniform, and
// 1e308 next to 1.5e308 is 0.4, 0.6 (their sum 2.5e308 is past the largest double, 1.8e308).
TEST(InferenceConfig, PriorWeightsNearTheLargestDoubleNormalise) {
  InferenceConfig c;
  c.prior = {1e308, 1e308, 1e308};
  std::vector<double> l(3);
  log_prior(c, l);
  for (const double v : l) EXPECT_NEAR(v, -std::log(3.0), 1e-12);
  c.prior = {1e308, 1.5e308};
  std::vector<double> two(2);
  log_prior(c, two);
  EXPECT_NEAR(std::exp(two[0]), 0.4, 1e-12);
  EXPECT_NEAR(std::exp(two[1]), 0.6, 1e-12);
}

TEST(InferenceConfig, ParametersByKey) {
  InferenceConfig c;
  const auto p = find_inference_parameter("window_s");
  ASSERT_TRUE(p);
  c.*(p->member) = 1.5;
  EXPECT_EQ(c.window_s, 1.5);
  EXPECT_FALSE(find_inference_parameter("gamma"));
  EXPECT_EQ(inference_parameters().size(), 16u);
  EXPECT_EQ(c.progress_beta, 0.0);  // RBII-2's progress source is off by default
  EXPECT_EQ(parse_action_subspace("full"), ActionSubspace::kFull);
  EXPECT_EQ(action_subspace_name(ActionSubspace::kActiveMode), "active-mode");
}

}  // namespace
}  // namespace telos::models
