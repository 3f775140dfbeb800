#include "telos/hardware/evdev_input.hpp"

#include <fcntl.h>
#include <linux/input.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "telos/core/input_error.hpp"

namespace telos::hardware {

std::string_view input_fault_name(InputFault fault) {
  switch (fault) {
    case InputFault::kNone:
      return "none";
    case InputFault::kEndOfFile:
      return "end-of-file";
    case InputFault::kDeviceGone:
      return "device-gone";
    case InputFault::kReadError:
      return "read-error";
  }
  return "unknown";
}

EvdevInput::EvdevInput(int fd, EvdevMapping mapping, std::string name)
    : fd_(fd), mapping_(std::move(mapping)), name_(std::move(name)) {
  partial_.reserve(sizeof(input_event));
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags < 0 || ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK) < 0)
    fail(InputFault::kReadError, errno);
}

EvdevInput EvdevInput::open(const std::string& path, EvdevMapping mapping) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    throw InputError(InputLocation(path),
                     std::string("cannot open the input device: ") + std::strerror(errno));
  }
  EvdevInput in(fd, std::move(mapping), path);
  in.resync();  // start from the device's current state, not from neutral
  return in;
}

EvdevInput::~EvdevInput() {
  if (fd_ >= 0) ::close(fd_);
}

EvdevInput::EvdevInput(EvdevInput&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)),
      mapping_(std::move(o.mapping_)),
      name_(std::move(o.name_)),
      current_(o.current_),
      pending_(o.pending_),
      presses_since_poll_(o.presses_since_poll_),
      dropping_(o.dropping_),
      fault_(o.fault_),
      fault_message_(std::move(o.fault_message_)),
      partial_(std::move(o.partial_)),
      events_(o.events_),
      frames_(o.frames_),
      dropped_(o.dropped_) {}

void EvdevInput::fail(InputFault fault, int err) {
  if (fault_ != InputFault::kNone) return;
  fault_ = fault;
  fault_message_ = name_ + ": " + std::string(input_fault_name(fault));
  if (err != 0) fault_message_ += std::string(" (") + std::strerror(err) + ")";
  current_ = InputSample{};
  current_.connected = false;
  pending_ = current_;
}

void EvdevInput::resync() {
  // Only real evdev devices answer these; on a pipe they fail and the last state stands.
  const auto axis = [&](const std::optional<AxisMapping>& m, double* out) {
    input_absinfo info{};
    if (m && ::ioctl(fd_, EVIOCGABS(m->code), &info) == 0) *out = m->normalize(info.value);
  };
  axis(mapping_.x, &pending_.x);
  axis(mapping_.y, &pending_.y);
  axis(mapping_.twist, &pending_.twist);
  axis(mapping_.pressure, &pending_.pressure);
  if (mapping_.mode_button) {
    std::array<std::uint8_t, KEY_MAX / 8 + 1> keys{};
    if (::ioctl(fd_, EVIOCGKEY(keys.size()), keys.data()) >= 0) {
      const std::uint16_t c = *mapping_.mode_button;
      pending_.mode_button = (keys[c / 8] & (1U << (c % 8))) != 0;
    }
  }
  current_ = pending_;
}

void EvdevInput::handle(std::uint16_t type, std::uint16_t code, std::int32_t value) {
  ++events_;
  if (type == EV_SYN) {
    if (code == SYN_DROPPED) {
      // The kernel's buffer overflowed: this frame is incomplete. Skip to the next report.
      dropping_ = true;
      ++dropped_;
    } else if (code == SYN_REPORT) {
      if (dropping_) {
        dropping_ = false;
        resync();
      } else {
        current_ = pending_;
        ++frames_;
      }
    }
    return;
  }
  if (dropping_) return;
  if (type == EV_ABS) {
    const auto set = [&](const std::optional<AxisMapping>& m, double* out) {
      if (m && m->code == code) *out = m->normalize(value);
    };
    set(mapping_.x, &pending_.x);
    set(mapping_.y, &pending_.y);
    set(mapping_.twist, &pending_.twist);
    set(mapping_.pressure, &pending_.pressure);
  } else if (type == EV_KEY && mapping_.mode_button && *mapping_.mode_button == code) {
    if (value == 1 && !pending_.mode_button) ++presses_since_poll_;
    if (value == 0 || value == 1) pending_.mode_button = value == 1;  // 2 is auto-repeat
  }
}

const InputSample& EvdevInput::poll() {
  if (fault_ != InputFault::kNone) return current_;
  std::array<std::uint8_t, sizeof(input_event) * 64> buffer{};
  while (true) {
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n < 0) {
      const int err = errno;
      if (err == EAGAIN || err == EWOULDBLOCK) break;
      if (err == EINTR) continue;
      fail(err == ENODEV ? InputFault::kDeviceGone : InputFault::kReadError, err);
      return current_;
    }
    if (n == 0) {
      fail(InputFault::kEndOfFile, 0);
      return current_;
    }
    std::size_t at = 0;
    const auto size = static_cast<std::size_t>(n);
    // Complete an event split across reads (a pipe may deliver any number of bytes).
    while (!partial_.empty() && at < size && partial_.size() < sizeof(input_event)) {
      partial_.push_back(buffer[at++]);
    }
    if (partial_.size() == sizeof(input_event)) {
      input_event e{};
      std::memcpy(&e, partial_.data(), sizeof e);
      partial_.clear();
      handle(e.type, e.code, e.value);
    }
    for (; at + sizeof(input_event) <= size; at += sizeof(input_event)) {
      input_event e{};
      std::memcpy(&e, buffer.data() + at, sizeof e);
      handle(e.type, e.code, e.value);
    }
    for (; at < size; ++at) partial_.push_back(buffer[at]);
  }
  current_.mode_presses = presses_since_poll_;
  presses_since_poll_ = 0;
  return current_;
}

}  // namespace telos::hardware
