#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "telos/models/inference/belief.hpp"

namespace telos::models {

/// One inference step of one estimator, as the metrics need it (docs/model.md, "Metrics").
struct StepRecord {
  std::size_t map = 0;        ///< the MAP goal g*_t
  double confidence = 0.0;    ///< C_t
  double p_true = 0.0;        ///< b_t(y_t), the belief in the true goal
  std::size_t true_goal = 0;  ///< y_t

  /// The record of `belief` against the true goal `true_goal`. @pre true_goal < belief.size().
  [[nodiscard]] static StepRecord of(const Belief& belief, std::size_t true_goal);
};

/// Progress points of the curves: 0.1, 0.2, …, 1.0.
inline constexpr std::size_t kProgressPoints = 10;

/// The per-step log-loss term `−log max(b, 1e−15)` (Eq. 16), with b capped at 1 so it is >= 0.
[[nodiscard]] double step_log_loss(double p_true);

/// One named metric value, for a sweep database or a JSON summary.
struct MetricField {
  std::string name;
  double value = 0.0;
};

/// Every inference metric of one estimator over one trial (docs/model.md, "Metrics").
struct EstimatorMetrics {
  std::size_t steps = 0;                 ///< M, the number of inference steps
  double correct_confident_pct = 0.0;    ///< % of steps with g* = y and C > δ1
  double incorrect_confident_pct = 0.0;  ///< % of steps with g* ≠ y and C > δ1
  double uncertain_pct = 0.0;            ///< % of steps with C <= δ1
  /// Eq. 16 over all steps; absent for a non-probabilistic estimator (amnesic).
  std::optional<double> log_loss;
  /// Cumulative curves at progress 0.1 … 1.0 (index k is progress (k+1)/10): the metric over
  /// the steps i with (i+1)/M <= p, and over the first step when no step is that early (M < 10).
  std::array<double, kProgressPoints> correct_confident_curve{};
  std::array<double, kProgressPoints> incorrect_confident_curve{};
  std::array<double, kProgressPoints> uncertain_curve{};
  std::array<double, kProgressPoints> log_loss_curve{};  ///< all 0 when `log_loss` is absent

  /// Every value with a stable name: "steps", "correct_confident_pct",
  /// "incorrect_confident_pct", "uncertain_pct", "log_loss", then the curves as
  /// "correct_confident_pct_at_10" … "_at_100", likewise "incorrect_confident_pct_at_*",
  /// "uncertain_pct_at_*" and "log_loss_at_*". The log-loss entries are omitted when absent.
  [[nodiscard]] std::vector<MetricField> fields() const;
};

/// The metrics of `records` (one per inference step, in order), with confidence threshold
/// `delta1`; `probabilistic` false leaves out the log-loss. @pre !records.empty().
[[nodiscard]] EstimatorMetrics compute_metrics(std::span<const StepRecord> records, double delta1,
                                               bool probabilistic);

}  // namespace telos::models
