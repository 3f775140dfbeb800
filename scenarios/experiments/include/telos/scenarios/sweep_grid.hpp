#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// One swept scenario key and the values it takes, in sweep order.
struct GridAxis {
  std::string key;                  ///< dotted scenario key path, e.g. "inference.delta"
  std::vector<std::string> values;  ///< each value as YAML text (numbers in shortest form)

  friend bool operator==(const GridAxis&, const GridAxis&) = default;
};

/// The cells of a sweep: the Cartesian product of its axes, in a fixed order. Cell `c` takes,
/// on axis `k`, the value whose index is digit `k` of `c` written in mixed radix with the LAST
/// axis varying fastest (as nested loops over the axes in the order they were added). A grid
/// without axes has one cell with no overrides.
class SweepGrid {
 public:
  /// Appends an axis. Throws `telos::InputError` naming `source` when the key is empty, already
  /// swept, or has no values. (A study's grid only names the values its cells use; a sweep's
  /// size is checked by `check_sweep_size`.)
  void add_axis(GridAxis axis, std::string_view source = "--grid");

  [[nodiscard]] const std::vector<GridAxis>& axes() const { return axes_; }
  /// The number of cells: the product of the axes' sizes (1 without axes).
  [[nodiscard]] std::size_t cell_count() const;
  /// The value index on each axis of cell `cell`. @pre cell < cell_count().
  [[nodiscard]] std::vector<std::size_t> value_indices(std::size_t cell) const;
  /// The overrides of cell `cell`, one per axis in axis order. @pre cell < cell_count().
  [[nodiscard]] std::vector<Override> cell(std::size_t cell) const;
  /// The grid as compact JSON, `[{"key":"inference.delta","values":["0","0.05",…]},…]`: the
  /// text that identifies it in a sweep id and in the database.
  [[nodiscard]] std::string to_json() const;
  /// The inverse of `to_json`. Throws `telos::InputError` naming `source` for malformed text.
  [[nodiscard]] static SweepGrid from_json(std::string_view json, std::string_view source);

  friend bool operator==(const SweepGrid&, const SweepGrid&) = default;

 private:
  std::vector<GridAxis> axes_;
};

/// Throws `telos::InputError` naming `source` when `grid` has more than `kMaxGridCells` cells or,
/// with `trials_per_cell` seeds per cell, would run more than `kMaxTrialsPerSweep` trials
/// (input_bounds.hpp).
void check_sweep_size(const SweepGrid& grid, std::uint64_t trials_per_cell,
                      std::string_view source);

/// "sweep cell C: key=value, …": a cell and its overrides as error messages name them.
[[nodiscard]] std::string describe_cell(std::size_t cell, const std::vector<Override>& values);

/// `n` evenly spaced numbers from `a` to `b` inclusive: a, then (a (n-1-i) + b i) / (n-1), then b,
/// each written in the shortest form that reads back exactly ("0.05", "10", "-1.5e-07").
/// n = 1 gives `a` alone. @pre n >= 1, a and b finite.
[[nodiscard]] std::vector<std::string> linspace_values(double a, double b, std::size_t n);

/// The values of `spec` for axis `key`: a range "a:b:n" (n >= 1 evenly spaced numbers from a to
/// b inclusive; n = 1 needs a = b) or a comma list "v1,v2,…" of YAML scalars (spaces around
/// items are dropped). Throws `telos::InputError` "`source`: key: expected …, got '…'".
[[nodiscard]] GridAxis parse_grid_values(std::string_view key, std::string_view spec,
                                         std::string_view source);

/// Parses "key.path=spec" (see `parse_grid_values`). Throws `telos::InputError` naming `source`
/// when there is no '=' or the key is empty.
[[nodiscard]] GridAxis parse_grid_axis(std::string_view text, std::string_view source = "--grid");

}  // namespace telos::scenarios
