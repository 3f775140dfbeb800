#include "telos/core/clock.hpp"

#include <cmath>

#include "telos/core/input_error.hpp"

namespace telos {

Clock::Clock(double dt_s) : dt_(dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    throw InputError("dt must be a positive number of seconds, got " + std::to_string(dt_s));
  }
}

std::int64_t Clock::ticks(double duration_s) const {
  return static_cast<std::int64_t>(std::llround(duration_s / dt_));
}

}  // namespace telos
