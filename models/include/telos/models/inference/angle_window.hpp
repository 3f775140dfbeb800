#pragma once

#include <cstddef>
#include <cstdint>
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
  bool advance(double t, double window_s, std::span<const double> angles, std::span<double> out,
               double* lowest);

  [[nodiscard]] bool empty() const { return count_ == 0; }
  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] std::size_t capacity() const { return times_.size(); }
  [[nodiscard]] std::size_t goal_count() const { return sums_.size(); }

  friend bool operator==(const AngleWindow&, const AngleWindow&) = default;

 private:
  void grow();

  std::vector<double> times_;          // ring of sample times
  std::vector<std::int64_t> samples_;  // ring of capacity × n fixed-point angles
  std::vector<std::int64_t> sums_;     // per-goal sum of the samples in the window
  std::size_t head_ = 0;               // index of the oldest sample
  std::size_t count_ = 0;
};

}  // namespace telos::models
