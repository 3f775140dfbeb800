#include "telos/hardware/protocol.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "telos/core/check.hpp"
#include "telos/hardware/crc32.hpp"

namespace telos::hardware {
namespace {

// Little-endian field access on a byte span whose length the caller has already checked.
class Writer {
 public:
  explicit Writer(std::span<std::uint8_t> out) : out_(out) {}
  void bytes(std::span<const std::uint8_t> b) {
    std::copy(b.begin(), b.end(), out_.begin() + static_cast<std::ptrdiff_t>(at_));
    at_ += b.size();
  }
  void u8(std::uint8_t v) { out_[at_++] = v; }
  void u16(std::uint16_t v) { uint_le(v, 2); }
  void u32(std::uint32_t v) { uint_le(v, 4); }
  void i64(std::int64_t v) { uint_le(static_cast<std::uint64_t>(v), 8); }
  void f64(double v) { uint_le(std::bit_cast<std::uint64_t>(v), 8); }
  void crc() { u32(crc32(out_.first(at_))); }
  [[nodiscard]] std::size_t size() const { return at_; }

 private:
  void uint_le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_[at_++] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  std::span<std::uint8_t> out_;
  std::size_t at_ = 0;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}
  std::uint8_t u8() { return in_[at_++]; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(uint_le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(uint_le(4)); }
  std::int64_t i64() { return static_cast<std::int64_t>(uint_le(8)); }
  double f64() { return std::bit_cast<double>(uint_le(8)); }
  void skip(std::size_t n) { at_ += n; }

 private:
  std::uint64_t uint_le(int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(in_[at_++]) << (8 * i);
    return v;
  }
  std::span<const std::uint8_t> in_;
  std::size_t at_ = 0;
};

std::uint16_t read_u16_at(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}
std::uint32_t read_u32_at(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
         (static_cast<std::uint32_t>(b[at + 2]) << 16) |
         (static_cast<std::uint32_t>(b[at + 3]) << 24);
}

// The checks shared by both packet kinds, in the order documented in docs/hardware.md.
PacketError check_envelope(std::span<const std::uint8_t> b,
                           const std::array<std::uint8_t, 4>& magic, std::size_t size) {
  if (b.size() < 6) return PacketError::kTooShort;
  if (!std::equal(magic.begin(), magic.end(), b.begin())) return PacketError::kBadMagic;
  if (read_u16_at(b, 4) != kProtocolVersion) return PacketError::kUnsupportedVersion;
  if (b.size() != size) return PacketError::kBadLength;
  if (crc32(b.first(size - 4)) != read_u32_at(b, size - 4)) return PacketError::kBadChecksum;
  return PacketError::kNone;
}

bool all_finite(const std::array<double, 6>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

std::string_view packet_error_name(PacketError error) {
  switch (error) {
    case PacketError::kNone:
      return "none";
    case PacketError::kTooShort:
      return "too-short";
    case PacketError::kBadMagic:
      return "bad-magic";
    case PacketError::kUnsupportedVersion:
      return "unsupported-version";
    case PacketError::kBadLength:
      return "bad-length";
    case PacketError::kBadChecksum:
      return "bad-checksum";
    case PacketError::kReservedNotZero:
      return "reserved-not-zero";
    case PacketError::kUnknownFlags:
      return "unknown-flags";
    case PacketError::kBadMode:
      return "bad-mode";
    case PacketError::kBadSequence:
      return "bad-sequence";
    case PacketError::kNonFinite:
      return "non-finite";
  }
  return "unknown";
}

CommandBytes encode_command(const CommandPacket& p) {
  TELOS_CHECK(p.mode == CommandMode::kJoint || p.mode == CommandMode::kCartesian,
              "command mode out of range");
  CommandBytes out{};
  Writer w(out);
  w.bytes(kCommandMagic);
  w.u16(kProtocolVersion);
  w.u16(p.flags);
  w.u32(p.sequence);
  w.u8(static_cast<std::uint8_t>(p.mode));
  w.u8(0);
  w.u8(0);
  w.u8(0);
  w.i64(p.tick);
  for (const double v : p.velocity) w.f64(v);
  w.f64(p.gripper_rate);
  w.crc();
  TELOS_CHECK(w.size() == kCommandPacketSize, "command layout");
  return out;
}

StateBytes encode_state(const StatePacket& p) {
  StateBytes out{};
  Writer w(out);
  w.bytes(kStateMagic);
  w.u16(kProtocolVersion);
  w.u16(p.status);
  w.u32(p.sequence);
  w.u32(p.command_sequence);
  w.i64(p.tick_echo);
  for (const double v : p.joint_angle) w.f64(v);
  for (const double v : p.joint_velocity) w.f64(v);
  w.f64(p.gripper);
  w.crc();
  TELOS_CHECK(w.size() == kStatePacketSize, "state layout");
  return out;
}

Parsed<CommandPacket> parse_command(std::span<const std::uint8_t> bytes) {
  Parsed<CommandPacket> out;
  out.error = check_envelope(bytes, kCommandMagic, kCommandPacketSize);
  if (!out.ok()) return out;
  Reader r(bytes);
  r.skip(6);
  CommandPacket& p = out.packet;
  p.flags = r.u16();
  p.sequence = r.u32();
  const std::uint8_t mode = r.u8();
  const bool reserved_zero = r.u8() == 0 && r.u8() == 0 && r.u8() == 0;
  p.tick = r.i64();
  for (double& v : p.velocity) v = r.f64();
  p.gripper_rate = r.f64();
  if (!reserved_zero) {
    out.error = PacketError::kReservedNotZero;
  } else if ((p.flags & ~command_flags::kAll) != 0) {
    out.error = PacketError::kUnknownFlags;
  } else if (mode > static_cast<std::uint8_t>(CommandMode::kCartesian)) {
    out.error = PacketError::kBadMode;
  } else if (p.sequence == 0) {
    out.error = PacketError::kBadSequence;
  } else if (!all_finite(p.velocity) || !std::isfinite(p.gripper_rate)) {
    out.error = PacketError::kNonFinite;
  }
  p.mode = out.ok() ? static_cast<CommandMode>(mode) : CommandMode::kJoint;
  if (!out.ok()) out.packet = CommandPacket{};
  return out;
}

Parsed<StatePacket> parse_state(std::span<const std::uint8_t> bytes) {
  Parsed<StatePacket> out;
  out.error = check_envelope(bytes, kStateMagic, kStatePacketSize);
  if (!out.ok()) return out;
  Reader r(bytes);
  r.skip(6);
  StatePacket& p = out.packet;
  p.status = r.u16();
  p.sequence = r.u32();
  p.command_sequence = r.u32();
  p.tick_echo = r.i64();
  for (double& v : p.joint_angle) v = r.f64();
  for (double& v : p.joint_velocity) v = r.f64();
  p.gripper = r.f64();
  if ((p.status & ~driver_status::kAll) != 0) {
    out.error = PacketError::kUnknownFlags;
  } else if (p.sequence == 0) {
    out.error = PacketError::kBadSequence;
  } else if (!all_finite(p.joint_angle) || !all_finite(p.joint_velocity) ||
             !std::isfinite(p.gripper)) {
    out.error = PacketError::kNonFinite;
  }
  if (!out.ok()) out.packet = StatePacket{};
  return out;
}

}  // namespace telos::hardware
