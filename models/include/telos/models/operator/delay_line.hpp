#pragma once

#include <array>
#include <cstddef>

#include "telos/core/check.hpp"

namespace telos::models {

/// A fixed-capacity ring buffer of the last `N` values pushed, for reaction delays. A value: it
/// copies with its contents and never touches the heap.
template <class T, std::size_t N>
class DelayLine {
 public:
  static constexpr std::size_t kCapacity = N;

  /// Appends `value`, dropping the oldest when full.
  void push(const T& value) {
    head_ = (head_ + 1) % N;
    values_[head_] = value;
    if (size_ < N) ++size_;
  }
  /// The value pushed `delay` pushes ago (0: the latest), or the oldest one held when fewer were
  /// pushed. @pre at least one value was pushed and `delay < N` (checked).
  [[nodiscard]] const T& delayed(std::size_t delay) const {
    TELOS_CHECK(size_ > 0, "DelayLine::delayed on an empty line");
    TELOS_CHECK(delay < N, "DelayLine delay beyond its capacity");
    const std::size_t d = delay < size_ ? delay : size_ - 1;
    return values_[(head_ + N - d) % N];
  }
  [[nodiscard]] std::size_t size() const { return size_; }

 private:
  std::array<T, N> values_{};
  std::size_t head_ = N - 1;
  std::size_t size_ = 0;
};

}  // namespace telos::models
