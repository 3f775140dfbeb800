#include "telos/models/inference/belief.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "telos/core/check.hpp"
#include "telos/models/inference/log_space.hpp"

namespace telos::models {

Belief::Belief(std::size_t n_goals) { resize(n_goals); }

void Belief::resize(std::size_t n_goals) {
  TELOS_CHECK(n_goals >= 1, "a belief needs at least one goal");
  log_.resize(n_goals);
  prob_.resize(n_goals);
  set_uniform();
}

void Belief::set_uniform() {
  const double n = static_cast<double>(log_.size());
  std::fill(log_.begin(), log_.end(), -std::log(n));
  std::fill(prob_.begin(), prob_.end(), 1.0 / n);
}

void Belief::normalise() {
  const std::size_t n = log_.size();
  double m = -std::numeric_limits<double>::infinity();
  for (const double v : log_) {
    TELOS_CHECK(!std::isnan(v) && v != std::numeric_limits<double>::infinity(),
                "belief logs must not be NaN or +inf");
    m = v > m ? v : m;
  }
  TELOS_CHECK(std::isfinite(m), "a belief needs one goal of non-zero probability");
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    prob_[i] = std::exp(log_[i] - m);
    s += prob_[i];
  }
  // s >= 1 (the maximum contributes e^0), so its log and the divisions are safe. Subtracting
  // m first keeps the logs exact near the maximum even when m is large (1e6).
  const double log_s = std::log(s);
  const double inv = 1.0 / s;
  for (std::size_t i = 0; i < n; ++i) {
    log_[i] = (log_[i] - m) - log_s;
    prob_[i] *= inv;
  }
}

void Belief::assign_log(std::span<const double> logs) {
  TELOS_CHECK(logs.size() == log_.size(), "one log value per goal");
  std::copy(logs.begin(), logs.end(), log_.begin());
  normalise();
}

void Belief::assign_weights(std::span<const double> weights) {
  TELOS_CHECK(weights.size() == log_.size(), "one weight per goal");
  double s = 0.0;
  for (const double w : weights) {
    TELOS_CHECK(std::isfinite(w) && w >= 0.0, "weights are finite and non-negative");
    s += w;
  }
  if (s <= 0.0) {
    set_uniform();
    return;
  }
  const double log_s = std::log(s);
  for (std::size_t i = 0; i < log_.size(); ++i) {
    prob_[i] = weights[i] / s;
    log_[i] =
        weights[i] > 0.0 ? std::log(weights[i]) - log_s : -std::numeric_limits<double>::infinity();
  }
}

std::size_t Belief::map_index() const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < prob_.size(); ++i) {
    if (prob_[i] > prob_[best]) best = i;
  }
  return best;
}

double Belief::confidence() const {
  if (prob_.size() == 1) return 1.0;
  const std::size_t best = map_index();
  double second = 0.0;
  for (std::size_t i = 0; i < prob_.size(); ++i) {
    if (i != best) second = std::max(second, prob_[i]);
  }
  const double c = std::clamp(prob_[best] - second, 0.0, 1.0);
  // 1 only when every other goal has probability 0 exactly (1 − 1e−17 would round to 1).
  return second > 0.0 ? std::min(c, std::nextafter(1.0, 0.0)) : c;
}

}  // namespace telos::models
