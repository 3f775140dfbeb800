#pragma once
// RBII's fusion and update done step by step, the way the estimator did them before its one-pass
// forms (ObservationSource::fuse overrides, fuse_scaled, the merged rbii_update): every source
// through `log_likelihood`, then `shift_to_zero_max` (first source) or `fuse_log_likelihood`,
// the prediction by `predict_transition`, the sum, and `Belief::normalise`. Tests hold the
// fast paths to these bit for bit.

#include <rapidcheck.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <vector>

#include "telos/models/inference/action_source.hpp"
#include "telos/models/inference/belief.hpp"
#include "telos/models/inference/inference_config.hpp"
#include "telos/models/inference/proximity_source.hpp"
#include "telos/models/inference/step_features.hpp"
#include "telos/models/inference/transition.hpp"
#include "telos/models/metrics/estimator_metrics.hpp"

namespace telos::models::testing {

/// True when `a` and `b` hold the same doubles bit for bit (−0 and +0 differ).
inline bool same_bits(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  }
  return true;
}

/// Random step features for `n` goals over `steps` steps: irregular step times (some long
/// enough to empty a 2 s window), distances in [0, 2] m with ties, angles in [0, π] with ties
/// and the exact π/2 of a vanished u_r, and steps without an action sample.
inline std::vector<StepFeatures> gen_step_features(std::size_t n, std::size_t steps) {
  std::vector<StepFeatures> out(steps);
  double t = 0.0;
  for (auto& f : out) {
    t += *rc::gen::element(0.1, 0.1, 0.1, 0.05, 0.3, 2.5);
    f.resize(n);
    f.time_s = t;
    for (double& d : f.distance)
      d = *rc::gen::inRange(0, 21) / 10.0 + *rc::gen::inRange(0, 7) * 1e-3;
    f.action_valid =
        *rc::gen::weightedOneOf<bool>({{3, rc::gen::just(true)}, {1, rc::gen::just(false)}});
    f.action_dims = 3;
    f.action_norm = f.action_valid ? 0.1 : 0.0;
    for (double& a : f.angle) {
      a = *rc::gen::weightedOneOf<double>({{1, rc::gen::just(std::numbers::pi / 2.0)},
                                           {1, rc::gen::element(0.0, std::numbers::pi)},
                                           {6, rc::gen::map(rc::gen::inRange(0, 10001), [](int k) {
                                              return std::numbers::pi * k / 10000.0;
                                            })}});
    }
  }
  return out;
}

/// Algorithm 1's update as predict_transition, a sum and a full normalisation.
inline void reference_rbii_update(std::span<const double> fused, double delta,
                                  std::span<const double> log_prior, bool first, Belief* belief) {
  const auto l = belief->mutable_log_values();
  if (first) {
    std::copy(log_prior.begin(), log_prior.end(), l.begin());
  } else {
    predict_transition(*belief, delta, l);
  }
  double m = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < l.size(); ++i) m = std::max(m, l[i] + fused[i]);
  if (m == -std::numeric_limits<double>::infinity()) {
    belief->normalise();
    return;
  }
  for (std::size_t i = 0; i < l.size(); ++i) l[i] += fused[i];
  belief->normalise();
}

/// RBII-2 (proximity, then action) on a sequence of steps, fused and updated step by step.
class ReferenceRbii2 {
 public:
  ReferenceRbii2(const InferenceConfig& config, std::size_t n_goals)
      : config_(config),
        proximity_(config.kappa),
        action_(config.beta, config.window_s,
                expected_window_samples(config.window_s, config.rate_hz),
                config.idle_action_weight),
        belief_(n_goals),
        log_prior_(n_goals),
        fused_(n_goals),
        scratch_(n_goals) {
    log_prior(config_, log_prior_);
    belief_.assign_log(log_prior_);
    action_.reset(n_goals, &action_state_);
  }

  void step(const StepFeatures& f) {
    if (proximity_.log_likelihood(f, &proximity_state_, fused_)) {
      shift_to_zero_max(fused_);
    } else {
      std::fill(fused_.begin(), fused_.end(), 0.0);
    }
    if (action_.log_likelihood(f, &action_state_, scratch_)) {
      fuse_log_likelihood(scratch_, fused_);
    }
    const double delta =
        started_ ? config_.step_delta(belief_.size(), f.time_s - last_time_s_, f.action_valid)
                 : 0.0;
    reference_rbii_update(fused_, delta, log_prior_, !started_, &belief_);
    started_ = true;
    last_time_s_ = f.time_s;
  }

  [[nodiscard]] const Belief& belief() const { return belief_; }

 private:
  InferenceConfig config_;
  ProximitySource proximity_;
  ActionSource action_;
  SourceState proximity_state_;
  SourceState action_state_;
  Belief belief_;
  std::vector<double> log_prior_;
  std::vector<double> fused_;
  std::vector<double> scratch_;
  bool started_ = false;
  double last_time_s_ = 0.0;
};

/// The mean over trajectories of each one's mean per-step log-loss of `ReferenceRbii2`.
inline double reference_mean_log_loss(const InferenceConfig& config, std::size_t n_goals,
                                      const std::vector<std::vector<StepFeatures>>& features,
                                      const std::vector<std::vector<std::size_t>>& labels) {
  double total = 0.0;
  for (std::size_t k = 0; k < features.size(); ++k) {
    ReferenceRbii2 rbii2(config, n_goals);
    double loss = 0.0;
    for (std::size_t i = 0; i < features[k].size(); ++i) {
      rbii2.step(features[k][i]);
      loss += step_log_loss(rbii2.belief().probability(labels[k][i]));
    }
    total += loss / static_cast<double>(features[k].size());
  }
  return total / static_cast<double>(features.size());
}

}  // namespace telos::models::testing
