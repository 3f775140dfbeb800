#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

namespace telos::models {

/// Tolerance of the window's boundary (s): a sample whose age `t − t_s` is at least
/// `W − kWindowToleranceS` has left the window (docs/model.md), so membership never depends on how
/// the step times round.
inline constexpr double kWindowToleranceS = 1e-9;

/// The moving average (docs/model.md): the per-goal mean of the action samples whose time lies in
/// `(t − W, t]` (a sample whose age is within `kWindowToleranceS` of W has left). Samples are kept
/// in a ring buffer; per-goal sums are held in 64-bit fixed point (2^−40 rad) so adding and
/// dropping samples is exact and the mean never drifts over a long run. A sample's angle is
/// therefore rounded to 2^−40 rad (about 1e−12).
class AngleWindow {
 public:
  /// Sizes for `n_goals` and room for `capacity` samples, and empties the window.
  /// @pre n_goals >= 1, capacity >= 1.
  void reset(std::size_t n_goals, std::size_t capacity);
  /// Drops samples with `t − time >= window_s − kWindowToleranceS` (no longer in `(t − W, t]`,
  /// decided with that tolerance).
  void evict(double t, double window_s);
  /// Adds the samples `angles` (one per goal, each in [0, π]) taken at time `t`.
  /// Allocates only when the window already holds `capacity` samples (the capacity doubles).
  /// @pre t is not earlier than the newest sample; angles.size() == goal count.
  void push(double t, std::span<const double> angles);
  /// Writes the mean angle per goal and returns the smallest of them. @pre !empty().
  double mean(std::span<double> out) const;
  /// One step of the moving average: `evict(t, window_s)`, then `push(t, angles)` unless
  /// `angles` is empty, then, unless the window is empty, `mean(out)` with the smallest mean in
  /// `*lowest`. Returns false when the window is empty. The same sums and means as the three
  /// calls (fixed-point sums are exact in any order), in one pass over the goals when at most
  /// one sample leaves. @pre as for the three calls; out.size() == goal count.
  /// The common step (a sample in, at most one out, no growth) is inline; the rest is
  /// `advance_general`.
  bool advance(double t, double window_s, std::span<const double> angles, std::span<double> out,
               double* lowest);

  [[nodiscard]] bool empty() const { return count_ == 0; }
  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] std::size_t capacity() const { return times_.size(); }
  [[nodiscard]] std::size_t goal_count() const { return sums_.size(); }

  friend bool operator==(const AngleWindow&, const AngleWindow&) = default;

  /// 2^40 fixed-point steps per radian: a sample `a` is held as `round(a · kScale)`.
  static constexpr double kScale = 1099511627776.0;

 private:
  // `advance` as evict, push and mean (any number of samples leaving, growth, no sample).
  bool advance_general(double t, double window_s, std::span<const double> angles,
                       std::span<double> out, double* lowest);
  void grow();

  std::vector<double> times_;          // ring of sample times
  std::vector<std::int64_t> samples_;  // ring of capacity × n fixed-point angles
  std::vector<std::int64_t> sums_;     // per-goal sum of the samples in the window
  std::size_t head_ = 0;               // index of the oldest sample
  std::size_t count_ = 0;
};

[[gnu::always_inline]] inline bool AngleWindow::advance(double t, double window_s,
                                                        std::span<const double> angles,
                                                        std::span<double> out, double* lowest) {
  const std::size_t n = sums_.size();
  const std::size_t cap = times_.size();
  const double leave_age = window_s - kWindowToleranceS;  // as in evict
  // The oldest sample leaves (when there is one); a second one leaving takes the general path.
  const bool one_leaves = count_ > 0 && t - times_[head_] >= leave_age;
  const std::size_t next = head_ + 1 == cap ? 0 : head_ + 1;
  const std::size_t kept = one_leaves ? count_ - 1 : count_;
  if (angles.size() != n || out.size() != n || kept == cap ||
      (one_leaves && kept > 0 && t - times_[next] >= leave_age)) [[unlikely]] {
    return advance_general(t, window_s, angles, out, lowest);
  }
  // The leaving sample's row (when one leaves) and the new sample's row; they are the same row
  // when the ring is full, so each goal's old value is read before the new one is written.
  const std::int64_t* old_row = one_leaves ? &samples_[head_ * n] : nullptr;
  if (one_leaves) head_ = next;
  const std::size_t slot = head_ + kept < cap ? head_ + kept : head_ + kept - cap;
  times_[slot] = t;
  std::int64_t* row = &samples_[slot * n];
  count_ = kept + 1;
  const double inv = (1.0 / kScale) / static_cast<double>(count_);
  std::int64_t* sums = sums_.data();
  double low = std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < n; ++g) {
    const double a = std::clamp(angles[g], 0.0, std::numbers::pi);
    const std::int64_t sample = static_cast<std::int64_t>(a * kScale + 0.5);  // as in push
    const std::int64_t sum = sums[g] - (old_row != nullptr ? old_row[g] : 0) + sample;
    row[g] = sample;
    sums[g] = sum;
    const double mean = static_cast<double>(sum) * inv;
    out[g] = mean;
    low = mean < low ? mean : low;
  }
  *lowest = low;
  return true;
}

}  // namespace telos::models
