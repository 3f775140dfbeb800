#pragma once

#include <cstddef>
#include <string_view>

namespace telos::scenarios {

/// The K-th of N deterministic slices of a sweep's (cell, trial) list, for schedulers without
/// MPI (job arrays, shell loops): trial `trial` of cell `cell` has the global index
/// `i = cell * trials + trial` and belongs to shard `(i mod N) + 1`. Slices interleave the
/// cells, so every shard gets a fair share of slow and fast cells. `1/1` is the whole sweep.
struct SweepShard {
  std::size_t index = 1;  ///< K, 1-based: 1 <= index <= count
  std::size_t count = 1;  ///< N >= 1

  /// True when trial `trial` of cell `cell` (of a sweep with `trials` per cell) is in this
  /// shard. @pre 1 <= index <= count.
  [[nodiscard]] bool contains(std::size_t cell, std::size_t trial, std::size_t trials) const {
    return (cell * trials + trial) % count == index - 1;
  }
  /// True for the whole sweep (1/1).
  [[nodiscard]] bool whole() const { return count == 1; }

  friend bool operator==(const SweepShard&, const SweepShard&) = default;
};

/// Parses `K/N` (whole numbers, 1 <= K <= N). Throws `telos::InputError` located at `source`
/// (e.g. "--shard") naming what was expected and what was given.
[[nodiscard]] SweepShard parse_shard(std::string_view text, std::string_view source = "--shard");

}  // namespace telos::scenarios
