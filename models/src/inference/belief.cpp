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
  logs_pending_ = false;
  const double n = static_cast<double>(log_.size());
  std::fill(log_.begin(), log_.end(), -std::log(n));
  std::fill(prob_.begin(), prob_.end(), 1.0 / n);
  update_decision();
}

void Belief::normalise() {
  if (logs_pending_) compute_pending_logs();
  double m = -std::numeric_limits<double>::infinity();
  for (const double v : log_) m = v > m ? v : m;  // a NaN never wins; the sum below finds it
  normalise_with_max(m);
}

void Belief::normalise_with_max(double max_log) {
  TELOS_CHECK(!logs_pending_, "the log buffer was written through mutable_log_values");
  const std::size_t n = log_.size();
  const double m = max_log;
  TELOS_CHECK(m != std::numeric_limits<double>::infinity(), "belief logs must not be NaN or +inf");
  TELOS_CHECK(std::isfinite(m), "a belief needs one goal of non-zero probability");
  // Raw pointers: the vectors' data would otherwise be reloaded after every libm call.
  double* const logs = log_.data();
  double* const probs = prob_.data();
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    probs[i] = std::exp(logs[i] - m);
    s += probs[i];
  }
  // With m finite, exp(v − m) is NaN only for a NaN log, and a NaN term makes the sum NaN:
  // one check here instead of one per entry.
  TELOS_CHECK(!std::isnan(s), "belief logs must not be NaN or +inf");
  // s >= 1 (the maximum contributes e^0), so its log and the divisions are safe. Subtracting
  // m first keeps the logs exact near the maximum even when m is large (1e6).
  const double log_s = std::log(s);
  const double inv = 1.0 / s;
  logs[0] = (logs[0] - m) - log_s;
  probs[0] *= inv;
  DecisionScan scan;
  scan.top = probs[0];
  for (std::size_t i = 1; i < n; ++i) {
    logs[i] = (logs[i] - m) - log_s;
    probs[i] *= inv;
    scan.add(i, probs[i]);
  }
  decision_ = finish(scan);
}

void Belief::assign_log(std::span<const double> logs) {
  TELOS_CHECK(logs.size() == log_.size(), "one log value per goal");
  logs_pending_ = false;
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
  pending_weight_sum_ = s;
  for (std::size_t i = 0; i < log_.size(); ++i) {
    prob_[i] = weights[i] / s;
    log_[i] = weights[i];
  }
  logs_pending_ = true;
  update_decision();
}

void Belief::compute_pending_logs() const {
  const double log_s = std::log(pending_weight_sum_);
  for (double& l : log_)
    l = l > 0.0 ? std::log(l) - log_s : -std::numeric_limits<double>::infinity();
  logs_pending_ = false;
}

void Belief::update_decision() {
  DecisionScan scan;
  scan.top = prob_[0];
  for (std::size_t i = 1; i < prob_.size(); ++i) scan.add(i, prob_[i]);
  decision_ = finish(scan);
}

std::size_t Belief::map_index() const { return decide().map; }

double Belief::confidence() const { return decide().confidence; }

}  // namespace telos::models
