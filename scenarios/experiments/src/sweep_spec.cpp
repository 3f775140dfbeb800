#include "telos/scenarios/sweep_spec.hpp"

#include <cstdio>

#include "telos/core/random_stream.hpp"
#include "telos/scenarios/hex_id.hpp"

namespace telos::scenarios {

std::string SweepSpec::id() const {
  // Fields separated by a byte that no field contains (the grid is JSON, the hash hex).
  const std::string text = "telos-sweep\x1f" + scenario_hash + "\x1f" + grid.to_json() + "\x1f" +
                           std::to_string(trials) + "\x1f" + std::to_string(seed);
  return hex_id(mix64(hash_name(text)));
}

std::uint64_t trial_seed(std::uint64_t sweep_seed, std::size_t cell, std::size_t trial) {
  const std::uint64_t per_cell = mix64(mix64(sweep_seed) ^ mix64(cell + 0x5ee9c311ULL));
  return mix64(per_cell ^ mix64(trial + 0x7e1a1c0deULL)) >> 1;
}

}  // namespace telos::scenarios
