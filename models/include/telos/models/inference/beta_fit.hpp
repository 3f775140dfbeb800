#pragma once

#include <cstddef>
#include <vector>

#include "telos/core/random_stream.hpp"
#include "telos/models/inference/angle_window.hpp"
#include "telos/models/inference/inference_config.hpp"
#include "telos/models/inference/step_features.hpp"

namespace telos::models {

/// RBII-2's mean log-loss over labelled trajectories as a function of β (Eq. 8–9, docs/model.md),
/// made cheap to evaluate: everything that does not depend on β — the proximity
/// log-likelihoods and the moving-average angles ā(g) — is computed once when steps are added,
/// so an evaluation only redoes `−β ā`, the fusion and the recursion. An evaluation gives
/// bit for bit the log-loss an `RbiiEstimator` from `make_rbii2` with that β would give.
class BetaObjective {
 public:
  /// Uses Δ, κ, W, rate and prior from `config` (β is the variable). Throws
  /// `telos::InputError` when `config` is invalid for `n_goals`. @pre n_goals >= 1.
  BetaObjective(const InferenceConfig& config, std::size_t n_goals);

  /// Starts a new trajectory: the belief restarts from the prior and the window empties.
  void begin_trajectory();
  /// Appends one inference step of the current trajectory with its true goal.
  /// @pre a trajectory was begun; features.size() == goal count; true_goal < goal count.
  void add_step(const StepFeatures& features, std::size_t true_goal);

  [[nodiscard]] std::size_t goal_count() const { return n_; }
  /// Trajectories with at least one step.
  [[nodiscard]] std::size_t trajectory_count() const;
  [[nodiscard]] std::size_t step_count() const { return true_goal_.size(); }

  /// (1/|T|) Σ_τ L_log(τ; β): the mean over trajectories of each one's mean per-step log-loss.
  /// @pre beta >= 0 and finite; trajectory_count() >= 1.
  [[nodiscard]] double mean_log_loss(double beta) const;

 private:
  InferenceConfig config_;
  std::size_t n_;
  std::vector<double> log_prior_;
  std::vector<std::size_t> starts_;  // first step of each trajectory
  AngleWindow window_;               // the current trajectory's moving average
  std::vector<double> mean_scratch_;
  std::vector<double> proximity_;    // per step, n values: −κ θ^d shifted to max 0
  std::vector<double> mean_angle_;   // per step, n values: ā(g), when has_action_
  std::vector<double> lowest_mean_;  // per step: min_g ā(g), when has_action_
  std::vector<char> has_action_;
  std::vector<double> action_weight_;  // per step: the action's weight (1, or the idle weight)
  std::vector<double> step_delta_;     // per step: Δ of the transition into it (0 at a first step)
  double last_time_s_ = 0.0;           // the time of the current trajectory's last step
  std::vector<std::size_t> true_goal_;
};

/// The outcome of a β search.
struct BetaFitResult {
  double beta = 0.0;           ///< β*
  double mean_log_loss = 0.0;  ///< the objective at β*
  int evaluations = 0;         ///< objective evaluations spent
};

/// Simulated annealing over β (docs/model.md): Gaussian proposals reflected into the range, with
/// step size and temperature both shrinking geometrically; the best point seen is returned.
struct AnnealingOptions {
  double beta_min = 0.0;
  double beta_max = 20.0;
  double start_beta = 1.0;            ///< the default β (docs/model.md, "One configuration")
  int iterations = 160;               ///< proposals after the start point
  double initial_step = 4.0;          ///< proposal standard deviation at the start
  double final_step = 0.01;           ///< … and at the end
  double initial_temperature = 0.05;  ///< in units of log-loss (nats)
  double final_temperature = 1e-5;
};

/// β* by simulated annealing, drawing from `rng` only: the same objective, options and stream
/// give the same β*. @pre beta_min <= start_beta <= beta_max, iterations >= 1.
[[nodiscard]] BetaFitResult fit_beta_annealing(const BetaObjective& objective,
                                               const AnnealingOptions& options, RandomStream& rng);

/// β* on the grid beta_min + k·step (k = 0, 1, …, up to beta_max), ties to the smaller β.
/// @pre step > 0, beta_min <= beta_max.
[[nodiscard]] BetaFitResult fit_beta_grid(const BetaObjective& objective, double beta_min,
                                          double beta_max, double step);

}  // namespace telos::models
