#pragma once

namespace telos::models {

/// Whether a fitted value sits at an end of the range it was searched over: within 1 % of the
/// range's width of it. A value there is bounded by the range, not by the data: the logs would
/// have taken it further (docs/model.md, "telos fit").
struct RangeEnds {
  bool at_lower = false;  ///< value − lo ≤ 0.01 · (hi − lo)
  bool at_upper = false;  ///< hi − value ≤ 0.01 · (hi − lo)
};

/// The ends of [lo, hi] that `value` sits at. @pre lo ≤ hi.
[[nodiscard]] constexpr RangeEnds range_ends(double value, double lo, double hi) {
  const double width = hi - lo;
  return {value - lo <= 0.01 * width, hi - value <= 0.01 * width};
}

}  // namespace telos::models
