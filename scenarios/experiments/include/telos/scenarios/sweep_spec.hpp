#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "telos/scenarios/sweep_grid.hpp"

namespace telos::scenarios {

/// What a sweep computes: a scenario (by hash), a grid of cells, `trials` seeds per cell and
/// the sweep's own seed. Two sweeps with equal specs produce identical `trials` tables.
struct SweepSpec {
  std::string scenario_hash;  ///< `TrialRunner::scenario_hash()`
  SweepGrid grid;             ///< the swept keys and values
  std::size_t trials = 1;     ///< seeds per cell, >= 1
  std::uint64_t seed = 1;     ///< the sweep seed: every trial seed derives from it

  /// The sweep id: 16 lower-case hex digits hashing the scenario hash, the grid's JSON, the
  /// trial count and the seed. A database holds results of exactly one sweep id.
  [[nodiscard]] std::string id() const;

  friend bool operator==(const SweepSpec&, const SweepSpec&) = default;
};

/// The seed of trial `trial` of cell `cell`: a function of (sweep seed, cell, trial) only, never
/// of the thread, the run order or a resume, mixed with `telos::mix64`. 63 bits, so it is stored
/// exactly in an SQLite INTEGER and can be passed back to `telos run --seed`.
[[nodiscard]] std::uint64_t trial_seed(std::uint64_t sweep_seed, std::size_t cell,
                                       std::size_t trial);

}  // namespace telos::scenarios
