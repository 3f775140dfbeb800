#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace telos::models {

/// A probability vector over goals, held in log space (docs/model.md). Both the normalised logs
/// `l(g) = log b(g)` and the probabilities `b(g)` are kept, so MAP, confidence and the
/// transition read them without recomputing. An entry may be `-inf` (probability 0); none is
/// ever NaN or `+inf`, and at least one is finite.
///
/// Storage is sized once by `resize`; `normalise`, `assign_log` and `assign_weights` never
/// allocate afterwards.
class Belief {
 public:
  /// An empty belief; call `resize` before use.
  Belief() = default;
  /// A uniform belief over `n_goals`. @pre n_goals >= 1.
  explicit Belief(std::size_t n_goals);

  /// Resizes to `n_goals` goals and sets the belief uniform. @pre n_goals >= 1.
  void resize(std::size_t n_goals);
  /// Sets the belief uniform without changing its size.
  void set_uniform();

  [[nodiscard]] std::size_t size() const { return prob_.size(); }
  /// The normalised log-probabilities, one per goal. After `assign_weights` they are computed
  /// on the first read (so a belief nobody reads in log space costs no logs): that read writes
  /// the belief's storage, so two threads must not make it at once on the same belief.
  [[nodiscard]] std::span<const double> log_values() const {
    if (logs_pending_) compute_pending_logs();
    return log_;
  }
  /// The probabilities, one per goal: finite, in [0, 1], summing to 1 within n·1e-16.
  [[nodiscard]] std::span<const double> probabilities() const { return prob_; }
  [[nodiscard]] double probability(std::size_t goal) const { return prob_[goal]; }

  /// The log buffer, for an update that writes unnormalised logs in place; call `normalise`
  /// afterwards. Entries must not be NaN or `+inf`, and at least one must be finite.
  [[nodiscard]] std::span<double> mutable_log_values() {
    if (logs_pending_) compute_pending_logs();
    return log_;
  }
  /// Normalises the log buffer with log-sum-exp and recomputes the probabilities.
  /// @pre the buffer holds no NaN or `+inf` and some finite entry (aborts otherwise).
  void normalise();
  /// `normalise` for an update that already knows the buffer's maximum: skips the pass that
  /// finds it. @pre `max_log` is the largest entry of the log buffer, as the scan
  /// `m = v > m ? v : m` from −inf finds it; the buffer's preconditions are as for `normalise`
  /// (aborts when `max_log` is +inf or −inf, or an entry is NaN).
  void normalise_with_max(double max_log);
  /// Sets the belief from unnormalised logs. @pre as for `normalise`; `logs.size() == size()`.
  void assign_log(std::span<const double> logs);
  /// Sets the belief proportional to non-negative `weights`, or uniform when they sum to 0
  /// (the amnesic rule of docs/model.md): `b(g) = w(g) / Σw`, and, when first read,
  /// `l(g) = log w(g) − log Σw` (−inf for a zero weight). @pre finite non-negative weights, one
  /// per goal.
  void assign_weights(std::span<const double> weights);

  /// The MAP goal (Eq. 5): the highest probability, ties to the lowest index.
  [[nodiscard]] std::size_t map_index() const;
  /// Confidence (Eq. 6): b(g*) − max over g ≠ g* of b(g), in [0, 1]; exactly 1 only when every
  /// other goal has probability 0 (and when there is one goal).
  [[nodiscard]] double confidence() const;

  /// `map_index()` and `confidence()` together.
  struct Decision {
    std::size_t map = 0;
    double confidence = 0.0;

    friend bool operator==(const Decision&, const Decision&) = default;
  };
  /// The decision of the current probabilities, kept up to date by every change to them (the
  /// normalisation finds it in its last pass over the goals).
  [[nodiscard]] Decision decide() const { return decision_; }

  /// Equal probabilities, logs (computed if pending) and decisions.
  friend bool operator==(const Belief& a, const Belief& b) {
    return a.prob_ == b.prob_ && a.decision_ == b.decision_ &&
           std::ranges::equal(a.log_values(), b.log_values());
  }

 private:
  // The best entry so far (ties keep the lower index) and the best of the others, for one more
  // probability p at index i.
  struct DecisionScan {
    std::size_t best = 0;
    double top = 0.0;
    double second = 0.0;
    void add(std::size_t i, double p) {
      if (p > top) {
        second = top;
        top = p;
        best = i;
      } else if (p > second) {
        second = p;
      }
    }
  };
  [[nodiscard]] Decision finish(const DecisionScan& scan) const {
    if (prob_.size() == 1) return {0, 1.0};
    const double c = std::clamp(scan.top - scan.second, 0.0, 1.0);
    // 1 only when every other goal has probability 0 exactly (1 − 1e−17 would round to 1).
    return {scan.best, scan.second > 0.0 ? std::min(c, std::nextafter(1.0, 0.0)) : c};
  }
  void update_decision();
  // Turns the weights held in `log_` (see `assign_weights`) into their normalised logs.
  void compute_pending_logs() const;

  // While `logs_pending_`, `log_` holds the weights of the last `assign_weights` and
  // `pending_weight_sum_` their sum.
  mutable std::vector<double> log_;
  mutable bool logs_pending_ = false;
  double pending_weight_sum_ = 0.0;
  std::vector<double> prob_;
  Decision decision_;
};

}  // namespace telos::models
