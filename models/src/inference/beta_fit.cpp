#include "telos/models/inference/beta_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "telos/core/check.hpp"
#include "telos/models/inference/action_source.hpp"
#include "telos/models/inference/annealing.hpp"
#include "telos/models/inference/belief.hpp"
#include "telos/models/inference/transition.hpp"
#include "telos/models/metrics/estimator_metrics.hpp"

namespace telos::models {

BetaObjective::BetaObjective(const InferenceConfig& config, std::size_t n_goals)
    : config_(config), n_(n_goals) {
  config_.validate(n_goals);
  log_prior_.resize(n_goals);
  log_prior(config_, log_prior_);
  mean_scratch_.resize(n_goals);
  window_.reset(n_goals, expected_window_samples(config_.window_s, config_.rate_hz));
}

void BetaObjective::begin_trajectory() {
  if (!starts_.empty() && starts_.back() == true_goal_.size()) return;  // the last one is empty
  starts_.push_back(true_goal_.size());
  window_.reset(n_, window_.capacity());
}

std::size_t BetaObjective::trajectory_count() const {
  std::size_t k = 0;
  for (std::size_t i = 0; i < starts_.size(); ++i) {
    const std::size_t end = i + 1 < starts_.size() ? starts_[i + 1] : true_goal_.size();
    if (end > starts_[i]) ++k;
  }
  return k;
}

void BetaObjective::add_step(const StepFeatures& features, std::size_t true_goal) {
  TELOS_CHECK(!starts_.empty(), "begin_trajectory before add_step");
  TELOS_CHECK(features.size() == n_ && true_goal < n_, "one feature per goal, goal in range");
  // The same arithmetic as ProximitySource and fuse_log_likelihood, done once.
  const std::size_t base = proximity_.size();
  proximity_.resize(base + n_);
  double m = -std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < n_; ++g) {
    proximity_[base + g] = -config_.kappa * features.distance[g];
    m = std::max(m, proximity_[base + g]);
  }
  for (std::size_t g = 0; g < n_; ++g) proximity_[base + g] -= m;
  double lowest = 0.0;
  const bool has =
      ActionSource::update_mean(features, config_.window_s, &window_, mean_scratch_, &lowest);
  mean_angle_.insert(mean_angle_.end(), mean_scratch_.begin(), mean_scratch_.end());
  lowest_mean_.push_back(lowest);
  // An idle step's stale window counts with weight w, as in ActionSource (0: not at all).
  const double w = features.action_valid ? 1.0 : config_.idle_action_weight;
  has_action_.push_back(has && w > 0.0 ? 1 : 0);
  action_weight_.push_back(w);
  const bool first = starts_.back() == true_goal_.size();
  step_delta_.push_back(
      first ? 0.0 : config_.step_delta(n_, features.time_s - last_time_s_, features.action_valid));
  last_time_s_ = features.time_s;
  true_goal_.push_back(true_goal);
}

double BetaObjective::mean_log_loss(double beta) const {
  TELOS_CHECK(std::isfinite(beta) && beta >= 0.0, "beta >= 0");
  Belief belief(n_);
  std::vector<double> fused(n_);
  double total = 0.0;
  std::size_t trajectories = 0;
  for (std::size_t t = 0; t < starts_.size(); ++t) {
    const std::size_t begin = starts_[t];
    const std::size_t end = t + 1 < starts_.size() ? starts_[t + 1] : true_goal_.size();
    if (end == begin) continue;
    double loss = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
      const std::span<const double> prox(&proximity_[i * n_], n_);
      std::span<const double> evidence = prox;  // without an action: the proximity alone
      if (has_action_[i] != 0) {
        // As ActionSource::fuse: the largest of scale · ā is scale · min ā (scale <= 0).
        const double scale = ActionSource::action_scale(action_weight_[i], beta);
        std::copy(prox.begin(), prox.end(), fused.begin());
        fuse_scaled(std::span<const double>(&mean_angle_[i * n_], n_), lowest_mean_[i], scale,
                    fused, false);
        evidence = fused;
      }
      rbii_update(evidence, step_delta_[i], log_prior_, i == begin, &belief);
      loss += step_log_loss(belief.probability(true_goal_[i]));
    }
    total += loss / static_cast<double>(end - begin);
    ++trajectories;
  }
  TELOS_CHECK(trajectories > 0, "the objective needs a labelled step");
  return total / static_cast<double>(trajectories);
}

BetaFitResult fit_beta_annealing(const BetaObjective& objective, const AnnealingOptions& o,
                                 RandomStream& rng) {
  const std::array<SearchDimension, 1> dims = {
      {{o.beta_min, o.beta_max, o.start_beta, o.initial_step, o.final_step}}};
  const AnnealingSchedule schedule{o.iterations, o.initial_temperature, o.final_temperature};
  const auto found =
      anneal([&](std::span<const double> x) { return objective.mean_log_loss(x[0]); }, dims,
             schedule, rng);
  return {found.x[0], found.value, found.evaluations};
}

BetaFitResult fit_beta_grid(const BetaObjective& objective, double beta_min, double beta_max,
                            double step) {
  TELOS_CHECK(step > 0.0 && beta_min <= beta_max, "a non-empty grid");
  BetaFitResult best{beta_min, objective.mean_log_loss(beta_min), 0};
  int evaluations = 1;
  for (long k = 1;; ++k) {
    const double b = beta_min + static_cast<double>(k) * step;
    if (b > beta_max * (1.0 + 1e-12)) break;
    const double f = objective.mean_log_loss(std::min(b, beta_max));
    ++evaluations;
    if (f < best.mean_log_loss) best = {std::min(b, beta_max), f, 0};
  }
  best.evaluations = evaluations;
  return best;
}

}  // namespace telos::models
