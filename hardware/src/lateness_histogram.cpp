#include "telos/hardware/lateness_histogram.hpp"

#include <algorithm>
#include <cmath>

#include "telos/core/check.hpp"

namespace telos::hardware {

LatenessHistogram::LatenessHistogram(std::int64_t range_us)
    : bins_(static_cast<std::size_t>(std::max<std::int64_t>(range_us, 1)) + 1, 0) {
  TELOS_CHECK(range_us >= 1, "histogram range must be at least 1 us");
}

void LatenessHistogram::add(std::int64_t lateness_ns) {
  const std::int64_t ns = std::max<std::int64_t>(lateness_ns, 0);
  // Bin b holds (b-1, b] µs, so that a percentile never understates the lateness.
  const std::int64_t us = (ns + 999) / 1000;
  const auto last = static_cast<std::int64_t>(bins_.size()) - 1;
  ++bins_[static_cast<std::size_t>(std::min(us, last))];
  ++count_;
  max_ns_ = std::max(max_ns_, ns);
  sum_ns_ += static_cast<double>(ns);
}

LatenessStats LatenessHistogram::stats() const {
  LatenessStats s;
  s.count = count_;
  if (count_ == 0) return s;
  s.max_s = static_cast<double>(max_ns_) * 1e-9;
  s.mean_s = sum_ns_ / static_cast<double>(count_) * 1e-9;
  const auto quantile = [&](double q) {
    const auto rank = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::ceil(q * static_cast<double>(count_))));
    std::int64_t seen = 0;
    for (std::size_t b = 0; b < bins_.size(); ++b) {
      seen += bins_[b];
      if (seen >= rank) {
        // The last bin is open-ended: report the exact maximum there.
        if (b + 1 == bins_.size()) return s.max_s;
        return std::min(static_cast<double>(b) * 1e-6, s.max_s);
      }
    }
    return s.max_s;
  };
  s.p50_s = quantile(0.50);
  s.p99_s = quantile(0.99);
  return s;
}

}  // namespace telos::hardware
