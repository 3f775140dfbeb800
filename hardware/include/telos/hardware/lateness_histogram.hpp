#pragma once

#include <cstdint>
#include <vector>

namespace telos::hardware {

/// Summary statistics of a set of latenesses, seconds.
struct LatenessStats {
  std::int64_t count = 0;
  double p50_s = 0.0;
  double p99_s = 0.0;
  double max_s = 0.0;
  double mean_s = 0.0;
};

/// Lateness samples in 1 µs bins up to `range_us` (larger ones share the last bin; the maximum
/// stays exact). Sized once: `add` never allocates.
class LatenessHistogram {
 public:
  /// @pre `range_us >= 1`.
  explicit LatenessHistogram(std::int64_t range_us = 200'000);
  /// Adds one sample (negative values count as 0).
  void add(std::int64_t lateness_ns);
  /// Percentiles are the upper edge of the bin holding the rank-⌈q·n⌉ sample (1 µs resolution).
  [[nodiscard]] LatenessStats stats() const;

 private:
  std::vector<std::uint32_t> bins_;
  std::int64_t count_ = 0;
  std::int64_t max_ns_ = 0;
  double sum_ns_ = 0.0;
};

}  // namespace telos::hardware
