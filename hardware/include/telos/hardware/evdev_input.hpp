#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "telos/hardware/evdev_mapping.hpp"
#include "telos/hardware/input_device.hpp"
#include "telos/hardware/input_sample.hpp"

namespace telos::hardware {

/// Reads Linux evdev `struct input_event` records from a file descriptor (a /dev/input/eventN
/// device, or a pipe in tests) without blocking, and keeps the latest complete frame (events up
/// to SYN_REPORT) mapped to an `InputSample`. After SYN_DROPPED it discards events to the next
/// SYN_REPORT and re-reads the device's state (EVIOCGABS / EVIOCGKEY, where the fd supports it).
/// When the device fails it records the fault and reads as neutral from then on; it never throws
/// after construction.
class EvdevInput final : public InputDevice {
 public:
  /// Takes ownership of `fd` (made non-blocking). `name` appears in messages.
  EvdevInput(int fd, EvdevMapping mapping, std::string name);
  /// Opens `path` read-only. Throws `telos::InputError` naming the path if it cannot.
  [[nodiscard]] static EvdevInput open(const std::string& path, EvdevMapping mapping);
  ~EvdevInput() override;
  EvdevInput(EvdevInput&& other) noexcept;
  EvdevInput& operator=(EvdevInput&&) = delete;
  EvdevInput(const EvdevInput&) = delete;
  EvdevInput& operator=(const EvdevInput&) = delete;

  /// Reads everything available and returns the current sample (neutral after a fault).
  const InputSample& poll() override;
  [[nodiscard]] InputFault fault() const override { return fault_; }
  /// e.g. "/dev/input/event3: device-gone (No such device)"; empty without a fault.
  [[nodiscard]] std::string fault_message() const override { return fault_message_; }
  [[nodiscard]] std::uint64_t events() const { return events_; }
  [[nodiscard]] std::uint64_t frames() const { return frames_; }
  [[nodiscard]] std::uint64_t dropped_frames() const { return dropped_; }

 private:
  void handle(std::uint16_t type, std::uint16_t code, std::int32_t value);
  void resync();
  void fail(InputFault fault, int err);

  int fd_ = -1;
  EvdevMapping mapping_;
  std::string name_;
  InputSample current_;
  InputSample pending_;
  int presses_since_poll_ = 0;
  bool dropping_ = false;
  InputFault fault_ = InputFault::kNone;
  std::string fault_message_;
  std::vector<std::uint8_t> partial_;  // bytes of an event split across reads
  std::uint64_t events_ = 0;
  std::uint64_t frames_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace telos::hardware
