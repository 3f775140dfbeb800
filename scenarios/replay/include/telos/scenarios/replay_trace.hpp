#pragma once

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace telos::scenarios {

/// A trial's `trace.csv` read back for a replay (columns as in the README): every cell as text,
/// with the estimators and goals found from the belief columns. Traces of `telos run`, of a
/// re-run sweep or study trial and of `telos hil` (no collision columns) all read the same way.
struct ReplayTrace {
  std::string source;                   ///< file name, for messages
  std::vector<std::string> columns;     ///< the header, in order
  std::vector<std::string> estimators;  ///< every `<e>` of a `<e>.map` column, in column order
  std::vector<std::string> goals;       ///< every `<g>` of the first estimator's `.p.<g>` columns
  std::vector<std::vector<std::string>> rows;  ///< one per tick, each as wide as the header

  /// The index of column `name`, or nothing.
  [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const;
  /// The index of column `name`. @pre the column exists (the reader checked the required ones).
  [[nodiscard]] std::size_t at(std::string_view name) const;
  /// Row `row`'s cell of column `column` as a number (the reader checked that it is one).
  [[nodiscard]] double number(std::size_t row, std::size_t column) const;
};

/// Reads a trace. Throws `telos::InputError` as `source:line:column: what was expected` for a
/// missing header or required column (t, q1…q6, gripper, ee_x/y/z, mode, true_goal, alpha,
/// uh_vx…uh_wz, ub_vx…ub_wz, at least one estimator with `.map`, `.confidence` and a `.p.<g>`
/// per goal), a row of the wrong width, no rows, or a numeric cell that is not a finite number.
[[nodiscard]] ReplayTrace read_replay_trace(std::istream& in, std::string_view source);

}  // namespace telos::scenarios
