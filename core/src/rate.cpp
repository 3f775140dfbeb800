#include "telos/core/rate.hpp"

#include <string>

#include "telos/core/input_error.hpp"

namespace telos {

Rate Rate::every(std::int64_t period, std::int64_t offset) {
  if (period < 1) {
    throw InputError("a rate's period must be at least 1 tick, got " + std::to_string(period));
  }
  if (offset < 0 || offset >= period) {
    throw InputError("a rate's offset must be in [0, " + std::to_string(period) + "), got " +
                     std::to_string(offset));
  }
  return Rate(period, offset);
}

}  // namespace telos
