#include "telos/hardware/recorded_input.hpp"

#include <cmath>
#include <utility>

#include "telos/core/check.hpp"

namespace telos::hardware {

RecordedInput::RecordedInput(models::DeviceLog log, double dt_s)
    : log_(std::move(log)), dt_s_(dt_s) {
  TELOS_CHECK(dt_s_ > 0.0 && std::isfinite(dt_s_), "RecordedInput needs dt > 0");
}

RecordedInput RecordedInput::load(const std::filesystem::path& path, double dt_s) {
  return RecordedInput(models::read_device_log(path), dt_s);
}

const InputSample& RecordedInput::poll() {
  if (fault_ != InputFault::kNone) return current_;
  const models::DeviceLogTick played = log_.at_tick(tick_, dt_s_);
  ++tick_;
  current_ = InputSample{};
  if (played.ended) {
    fault_ = InputFault::kEndOfFile;
    fault_message_ = log_.source + ": " + std::string(input_fault_name(fault_)) + " (played out)";
    current_.connected = false;
    return current_;
  }
  current_.x = played.signal.axes[0];
  current_.y = played.signal.axes[1];
  current_.twist = played.signal.axes[2];
  current_.mode_button = played.signal.button;
  current_.mode_presses = played.presses;
  current_.pressure = played.signal.pressure;
  return current_;
}

}  // namespace telos::hardware
