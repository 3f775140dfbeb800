#include "telos/models/inference/inference_config.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "telos/core/check.hpp"
#include "telos/core/format_double.hpp"
#include "telos/core/input_error.hpp"
#include "telos/models/inference/transition.hpp"

namespace telos::models {

namespace {

constexpr std::array<InferenceParameter, 16> kParameters = {{
    {"delta", &InferenceConfig::delta},
    {"beta", &InferenceConfig::beta},
    {"kappa", &InferenceConfig::kappa},
    {"max_distance", &InferenceConfig::max_distance},
    {"window_s", &InferenceConfig::window_s},
    {"memory_cost_scale", &InferenceConfig::memory_cost_scale},
    {"delta1", &InferenceConfig::delta1},
    {"delta2", &InferenceConfig::delta2},
    {"delta3", &InferenceConfig::delta3},
    {"rate_hz", &InferenceConfig::rate_hz},
    {"beta_grid_min", &InferenceConfig::beta_grid_min},
    {"beta_grid_max", &InferenceConfig::beta_grid_max},
    {"beta_grid_points", &InferenceConfig::beta_grid_points},
    {"idle_action_weight", &InferenceConfig::idle_action_weight},
    {"idle_switch_scale", &InferenceConfig::idle_switch_scale},
    {"progress_beta", &InferenceConfig::progress_beta},
}};

// A bound in a message: six significant digits ("0.666667").
std::string bound_text(double x) {
  std::array<char, 32> buf{};
  const int k = std::snprintf(buf.data(), buf.size(), "%.6g", x);
  return std::string(buf.data(), static_cast<std::size_t>(k));
}

InferenceConfig::Problem problem(std::string_view key, const std::string& expected, double got) {
  const std::string full = "inference." + std::string(key);
  return {full, full + ": expected " + expected + ", got " + format_double(got)};
}

}  // namespace

std::string_view action_subspace_name(ActionSubspace subspace) {
  return subspace == ActionSubspace::kFull ? "full" : "active-mode";
}

std::optional<ActionSubspace> parse_action_subspace(std::string_view name) {
  if (name == "full") return ActionSubspace::kFull;
  if (name == "active-mode") return ActionSubspace::kActiveMode;
  return std::nullopt;
}

std::span<const InferenceParameter> inference_parameters() { return kParameters; }

std::optional<InferenceParameter> find_inference_parameter(std::string_view key) {
  for (const auto& p : kParameters) {
    if (p.key == key) return p;
  }
  return std::nullopt;
}

std::optional<InferenceConfig::Problem> InferenceConfig::find_problem(std::size_t n_goals) const {
  const double n = static_cast<double>(n_goals);
  if (n_goals == 0) {
    if (!(delta >= 0.0 && delta < 1.0)) return problem("delta", "a value in [0, 1)", delta);
  } else if (const double delta_max = (n - 1.0) / n; !(delta >= 0.0 && delta <= delta_max)) {
    return problem("delta",
                   "a value in [0, " + bound_text(delta_max) + "] for " + std::to_string(n_goals) +
                       (n_goals == 1 ? " goal" : " goals"),
                   delta);
  }
  const auto finite_at_least = [](double v, double lo) { return std::isfinite(v) && v >= lo; };
  const auto finite_positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (switch_rate_hz && !finite_at_least(*switch_rate_hz, 0.0)) {
    return problem("switch_rate_hz", "a finite rate >= 0 (Hz)", *switch_rate_hz);
  }
  if (!finite_at_least(beta, 0.0)) return problem("beta", "a finite value >= 0", beta);
  if (!finite_at_least(kappa, 0.0)) return problem("kappa", "a finite value >= 0 (1/m)", kappa);
  if (!finite_positive(max_distance)) {
    return problem("max_distance", "a finite distance > 0 (m)", max_distance);
  }
  if (!finite_positive(window_s)) return problem("window_s", "a finite time > 0 (s)", window_s);
  if (!finite_at_least(memory_cost_scale, 0.0)) {
    return problem("memory_cost_scale", "a finite value >= 0 (1/m)", memory_cost_scale);
  }
  if (!(delta1 >= 0.0 && delta1 < 1.0)) return problem("delta1", "a value in [0, 1)", delta1);
  if (!(delta2 > delta1 && delta2 <= 1.0)) {
    return problem("delta2", "a value in (delta1, 1] = (" + format_double(delta1) + ", 1]", delta2);
  }
  if (!(delta3 >= 0.0 && delta3 <= 1.0)) return problem("delta3", "a value in [0, 1]", delta3);
  if (!finite_positive(rate_hz)) return problem("rate_hz", "a finite rate > 0 (Hz)", rate_hz);
  if (!finite_positive(beta_grid_min)) {
    return problem("beta_grid_min", "a finite value > 0 (1/rad)", beta_grid_min);
  }
  if (!(std::isfinite(beta_grid_max) && beta_grid_max >= beta_grid_min)) {
    return problem("beta_grid_max",
                   "a finite value >= beta_grid_min = " + format_double(beta_grid_min),
                   beta_grid_max);
  }
  if (!(beta_grid_points >= 1.0 && beta_grid_points <= 256.0 &&
        beta_grid_points == std::floor(beta_grid_points))) {
    return problem("beta_grid_points", "a whole number in [1, 256]", beta_grid_points);
  }
  if (!(idle_action_weight >= 0.0 && idle_action_weight <= 1.0)) {
    return problem("idle_action_weight", "a value in [0, 1]", idle_action_weight);
  }
  if (!(idle_switch_scale >= 0.0 && idle_switch_scale <= 1.0)) {
    return problem("idle_switch_scale", "a value in [0, 1]", idle_switch_scale);
  }
  if (!finite_at_least(progress_beta, 0.0)) {
    return problem("progress_beta", "a finite value >= 0 (s/m)", progress_beta);
  }
  if (n_goals > 0 && !prior.empty()) {
    if (prior.size() != n_goals) {
      return Problem{"inference.prior", "inference.prior: expected " + std::to_string(n_goals) +
                                            " weights (one per goal), got " +
                                            std::to_string(prior.size())};
    }
    for (std::size_t i = 0; i < prior.size(); ++i) {
      if (!finite_positive(prior[i])) {
        return Problem{"inference.prior", "inference.prior[" + std::to_string(i) +
                                              "]: expected a finite weight > 0, got " +
                                              format_double(prior[i])};
      }
    }
  }
  return std::nullopt;
}

std::vector<double> InferenceConfig::beta_grid() const {
  const auto k = static_cast<std::size_t>(beta_grid_points);
  std::vector<double> grid(k, beta_grid_min);
  const double log_ratio = std::log(beta_grid_max / beta_grid_min);
  for (std::size_t i = 1; i < k; ++i) {
    grid[i] =
        beta_grid_min * std::exp(log_ratio * static_cast<double>(i) / static_cast<double>(k - 1));
  }
  if (k > 1) grid[k - 1] = beta_grid_max;
  return grid;
}

double InferenceConfig::step_delta(std::size_t n_goals, double dt_s, bool commanded) const {
  // At the default scale an idle step is an ordinary one, with the same arithmetic.
  const bool full_speed = commanded || idle_switch_scale == 1.0;
  if (!switch_rate_hz) return full_speed ? delta : idle_switch_scale * delta;
  return switch_delta(*switch_rate_hz, full_speed ? dt_s : idle_switch_scale * dt_s, n_goals);
}

void InferenceConfig::validate(std::size_t n_goals) const {
  if (const auto p = find_problem(n_goals)) throw InputError(p->message);
}

void log_prior(const InferenceConfig& config, std::span<double> out) {
  const std::size_t n = out.size();
  TELOS_CHECK(n >= 1, "a prior over at least one goal");
  if (config.prior.empty()) {
    const double l = -std::log(static_cast<double>(n));
    for (double& v : out) v = l;
    return;
  }
  TELOS_CHECK(config.prior.size() == n, "the prior has one weight per goal");
  double total = 0.0;
  for (const double w : config.prior) total += w;
  double log_total = std::log(total);
  if (!std::isfinite(total)) {
    // Weights near the largest double overflow their sum: add them scaled by 2^-k (exact) so
    // that the largest lies in [1, 2), then add k log 2 back.
    const int k = std::ilogb(*std::max_element(config.prior.begin(), config.prior.end()));
    double scaled = 0.0;
    for (const double w : config.prior) scaled += std::ldexp(w, -k);
    log_total = std::log(scaled) + static_cast<double>(k) * std::numbers::ln2;
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = std::log(config.prior[i]) - log_total;
}

}  // namespace telos::models
