#include "telos/hardware/protocol.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

#include "telos/hardware/crc32.hpp"

namespace telos::hardware {
namespace {

std::span<const std::uint8_t> as_bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  // The CRC-32/ISO-HDLC catalogue check: crc32("123456789") = 0xCBF43926; of nothing, 0.
  EXPECT_EQ(crc32(as_bytes("123456789")), 0xCBF43926U);
  EXPECT_EQ(crc32({}), 0U);
  // "a" = 0xE8B7BE43 (as zlib.crc32(b"a") prints).
  EXPECT_EQ(crc32(as_bytes("a")), 0xE8B7BE43U);
}

CommandPacket sample_command() {
  CommandPacket p;
  p.flags = command_flags::kClamped;
  p.sequence = 0x01020304;
  p.mode = CommandMode::kCartesian;
  p.tick = 258;  // 0x0102
  p.velocity = {0.1, -0.2, 0.0, 0.0, 0.5, -0.5};
  p.gripper_rate = 1.0;
  return p;
}

TEST(Protocol, CommandLayoutIsLittleEndianAtTheDocumentedOffsets) {
  const CommandBytes b = encode_command(sample_command());
  ASSERT_EQ(b.size(), 84U);
  EXPECT_EQ(b[0], 'T');
  EXPECT_EQ(b[3], 'M');
  EXPECT_EQ(b[4], 1);  // version 1, low byte first
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(b[6], 1);     // flags: clamped = bit 0
  EXPECT_EQ(b[8], 0x04);  // sequence 0x01020304, little-endian
  EXPECT_EQ(b[11], 0x01);
  EXPECT_EQ(b[12], 1);  // mode Cartesian
  EXPECT_EQ(b[13] | b[14] | b[15], 0);
  EXPECT_EQ(b[16], 0x02);  // tick 258 = 0x0102
  EXPECT_EQ(b[17], 0x01);
  // velocity[0] = 0.1 = 0x3FB999999999999A; its lowest byte comes first at offset 24.
  EXPECT_EQ(b[24], 0x9A);
  EXPECT_EQ(b[31], 0x3F);
  // gripper_rate 1.0 = 0x3FF0000000000000 at offset 72: top bytes at 78, 79.
  EXPECT_EQ(b[78], 0xF0);
  EXPECT_EQ(b[79], 0x3F);
  const std::uint32_t crc = crc32(std::span<const std::uint8_t>(b.data(), 80));
  EXPECT_EQ(b[80], crc & 0xFF);
  EXPECT_EQ(b[83], crc >> 24);
}

TEST(Protocol, StateLayoutPutsTheChecksumLast) {
  StatePacket s;
  s.status = driver_status::kWatchdog | driver_status::kJointLimit;  // 0b101
  s.sequence = 7;
  s.command_sequence = 6;
  s.tick_echo = -1;
  const StateBytes b = encode_state(s);
  ASSERT_EQ(b.size(), 132U);
  EXPECT_EQ(b[3], 'T');
  EXPECT_EQ(b[6], 5);
  EXPECT_EQ(b[8], 7);
  EXPECT_EQ(b[12], 6);
  for (int i = 16; i < 24; ++i) EXPECT_EQ(b[i], 0xFF) << "tick_echo -1 is all ones";
  const std::uint32_t crc = crc32(std::span<const std::uint8_t>(b.data(), 128));
  EXPECT_EQ(b[128] | (b[129] << 8) | (b[130] << 16) | (static_cast<std::uint32_t>(b[131]) << 24),
            crc);
}

TEST(Protocol, RoundTripsBothKinds) {
  const CommandPacket c = sample_command();
  const CommandBytes cb = encode_command(c);
  const auto pc = parse_command(cb);
  ASSERT_TRUE(pc.ok()) << packet_error_name(pc.error);
  EXPECT_EQ(pc.packet, c);

  StatePacket s;
  s.sequence = 3;
  s.joint_angle = {1, 2, 3, 4, 5, 6};
  s.joint_velocity = {-0.1, 0, 0, 0, 0, 0.25};
  s.gripper = 0.5;
  const auto ps = parse_state(encode_state(s));
  ASSERT_TRUE(ps.ok());
  EXPECT_EQ(ps.packet, s);
}

// Re-signs a command after editing its bytes, so that only the edited field is wrong.
CommandBytes resign(CommandBytes b) {
  const std::uint32_t crc = crc32(std::span<const std::uint8_t>(b.data(), 80));
  for (int i = 0; i < 4; ++i) b[80 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  return b;
}

TEST(Protocol, RejectsEachKindOfMalformedCommandWithItsReason) {
  const CommandBytes good = encode_command(sample_command());
  const auto err = [](std::span<const std::uint8_t> b) { return parse_command(b).error; };

  EXPECT_EQ(err(std::span<const std::uint8_t>(good.data(), 5)), PacketError::kTooShort);
  EXPECT_EQ(err(std::span<const std::uint8_t>(good.data(), 83)), PacketError::kBadLength);
  std::vector<std::uint8_t> longer(good.begin(), good.end());
  longer.push_back(0);
  EXPECT_EQ(err(longer), PacketError::kBadLength);

  CommandBytes b = good;
  b[0] = 'X';
  EXPECT_EQ(err(b), PacketError::kBadMagic);
  EXPECT_EQ(err(encode_state(StatePacket{})), PacketError::kBadMagic) << "a state is no command";
  b = good;
  b[4] = 2;
  EXPECT_EQ(err(resign(b)), PacketError::kUnsupportedVersion);
  b = good;
  b[40] ^= 0x10;
  EXPECT_EQ(err(b), PacketError::kBadChecksum);
  b = good;
  b[14] = 1;
  EXPECT_EQ(err(resign(b)), PacketError::kReservedNotZero);
  b = good;
  b[7] = 0x80;
  EXPECT_EQ(err(resign(b)), PacketError::kUnknownFlags);
  b = good;
  b[12] = 2;
  EXPECT_EQ(err(resign(b)), PacketError::kBadMode);
  b = good;
  b[8] = b[9] = b[10] = b[11] = 0;
  EXPECT_EQ(err(resign(b)), PacketError::kBadSequence);

  CommandPacket nan = sample_command();
  nan.velocity[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(err(encode_command(nan)), PacketError::kNonFinite);
  CommandPacket inf = sample_command();
  inf.gripper_rate = std::numeric_limits<double>::infinity();
  EXPECT_EQ(err(encode_command(inf)), PacketError::kNonFinite);
}

TEST(Protocol, ErrorNamesAreDistinct) {
  std::vector<std::string_view> names;
  for (int i = 0; i < kPacketErrorCount; ++i) {
    names.push_back(packet_error_name(static_cast<PacketError>(i)));
    EXPECT_NE(names.back(), "unknown");
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::unique(names.begin(), names.end()), names.end());
}

RC_GTEST_PROP(ProtocolProperty, AnyFiniteCommandRoundTrips, ()) {
  CommandPacket p;
  p.flags = *rc::gen::inRange<std::uint16_t>(0, command_flags::kAll + 1);
  p.sequence = *rc::gen::inRange<std::uint32_t>(1, 0xFFFFFFFFU);
  p.mode = *rc::gen::element(CommandMode::kJoint, CommandMode::kCartesian);
  p.tick = *rc::gen::arbitrary<std::int64_t>();
  for (double& v : p.velocity)
    v = *rc::gen::map(rc::gen::arbitrary<int>(),
                      [](int i) { return static_cast<double>(i) * 1e-6; });
  p.gripper_rate = *rc::gen::inRange(-100, 100) * 0.01;
  const auto parsed = parse_command(encode_command(p));
  RC_ASSERT(parsed.ok());
  RC_ASSERT(parsed.packet == p);
}

RC_GTEST_PROP(ProtocolProperty, ASingleChangedByteIsAlwaysRejected, ()) {
  StatePacket s;
  s.sequence = *rc::gen::inRange<std::uint32_t>(1, 1000000);
  s.joint_angle[0] = *rc::gen::inRange(-300, 300) * 0.01;
  StateBytes b = encode_state(s);
  const auto at = *rc::gen::inRange<std::size_t>(0, b.size());
  const auto x = *rc::gen::inRange<int>(1, 256);
  b[at] = static_cast<std::uint8_t>(b[at] ^ x);
  // CRC-32 detects every error confined to 32 consecutive bits, so one byte never slips through.
  RC_ASSERT(!parse_state(b).ok());
}

RC_GTEST_PROP(ProtocolProperty, ArbitraryBytesNeverCrashAndRarelyParse, ()) {
  const auto bytes =
      *rc::gen::container<std::vector<std::uint8_t>>(rc::gen::arbitrary<std::uint8_t>());
  const auto c = parse_command(bytes);
  const auto s = parse_state(bytes);
  RC_ASSERT(!(c.ok() && s.ok()));
  if (!c.ok()) RC_ASSERT(c.packet == CommandPacket{});
}

}  // namespace
}  // namespace telos::hardware
