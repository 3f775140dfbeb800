#include "telos/models/inference/angle_window.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "telos/core/check.hpp"

namespace telos::models {

namespace {
constexpr double kScale = AngleWindow::kScale;
constexpr double kInvScale = 1.0 / kScale;
// Sums stay below 2^63 for this many samples of at most π each (π · 2^40 · 2^21 < 2^63).
constexpr std::size_t kMaxSamples = std::size_t{1} << 21;
}  // namespace

void AngleWindow::reset(std::size_t n_goals, std::size_t capacity) {
  TELOS_CHECK(n_goals >= 1 && capacity >= 1, "a window for at least one goal and one sample");
  times_.assign(capacity, 0.0);
  samples_.assign(capacity * n_goals, 0);
  sums_.assign(n_goals, 0);
  head_ = 0;
  count_ = 0;
}

void AngleWindow::evict(double t, double window_s) {
  const std::size_t n = sums_.size();
  const std::size_t cap = times_.size();
  // Membership is decided with a tolerance, not by rounding: at 10 Hz, t − t_s for a sample
  // exactly W old comes out a few ulp either side of W depending on the tick.
  const double leave_age = window_s - kWindowToleranceS;
  while (count_ > 0 && t - times_[head_] >= leave_age) {
    const std::int64_t* row = &samples_[head_ * n];
    for (std::size_t g = 0; g < n; ++g) sums_[g] -= row[g];
    head_ = head_ + 1 == cap ? 0 : head_ + 1;
    --count_;
  }
}

void AngleWindow::grow() {
  const std::size_t n = sums_.size();
  const std::size_t cap = times_.size();
  std::vector<double> times(2 * cap, 0.0);
  std::vector<std::int64_t> samples(2 * cap * n, 0);
  for (std::size_t k = 0; k < count_; ++k) {
    const std::size_t from = (head_ + k) % cap;
    times[k] = times_[from];
    std::copy_n(&samples_[from * n], n, &samples[k * n]);
  }
  times_ = std::move(times);
  samples_ = std::move(samples);
  head_ = 0;
}

void AngleWindow::push(double t, std::span<const double> angles) {
  const std::size_t n = sums_.size();
  TELOS_CHECK(angles.size() == n, "one angle per goal");
  TELOS_CHECK(count_ < kMaxSamples, "too many samples in one averaging window");
  if (count_ == times_.size()) grow();
  const std::size_t cap = times_.size();
  const std::size_t slot = head_ + count_ < cap ? head_ + count_ : head_ + count_ - cap;
  times_[slot] = t;
  std::int64_t* row = &samples_[slot * n];
  for (std::size_t g = 0; g < n; ++g) {
    const double a = std::clamp(angles[g], 0.0, std::numbers::pi);
    row[g] = static_cast<std::int64_t>(a * kScale + 0.5);  // round half up; a >= 0
    sums_[g] += row[g];
  }
  ++count_;
}

bool AngleWindow::advance_general(double t, double window_s, std::span<const double> angles,
                                  std::span<double> out, double* lowest) {
  evict(t, window_s);
  if (!angles.empty()) push(t, angles);
  if (empty()) return false;
  *lowest = mean(out);
  return true;
}

double AngleWindow::mean(std::span<double> out) const {
  TELOS_CHECK(count_ > 0 && out.size() == sums_.size(), "the mean of a non-empty window");
  const double inv = kInvScale / static_cast<double>(count_);
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < sums_.size(); ++g) {
    out[g] = static_cast<double>(sums_[g]) * inv;
    lowest = out[g] < lowest ? out[g] : lowest;
  }
  return lowest;
}

}  // namespace telos::models
