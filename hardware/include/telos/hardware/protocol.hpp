#pragma once
/// @file The telos robot-link protocol, version 1: fixed-size little-endian UDP datagrams between
/// telos and a robot driver. docs/hardware.md gives the layout byte by byte.
///
/// * telos → driver: one `CommandPacket` per tick (84 bytes).
/// * driver → telos: one `StatePacket` per driver tick (132 bytes).
///
/// Every packet ends with a CRC-32 of all bytes before it. Parsing never reads outside the given
/// bytes and never trusts a field before the length, magic, version and checksum are checked.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace telos::hardware {

/// The protocol version this build speaks (bytes 4–5 of every packet).
inline constexpr std::uint16_t kProtocolVersion = 1;
inline constexpr std::size_t kCommandPacketSize = 84;
inline constexpr std::size_t kStatePacketSize = 132;
/// The largest datagram either side ever sends; receive buffers are larger to detect oversize.
inline constexpr std::size_t kMaxPacketSize = kStatePacketSize;
/// "TLCM" and "TLST" as the first four bytes.
inline constexpr std::array<std::uint8_t, 4> kCommandMagic = {'T', 'L', 'C', 'M'};
inline constexpr std::array<std::uint8_t, 4> kStateMagic = {'T', 'L', 'S', 'T'};

/// What the six command values mean.
enum class CommandMode : std::uint8_t {
  kJoint = 0,      ///< joint velocities q̇1..q̇6, rad/s
  kCartesian = 1,  ///< twist [vx vy vz wx wy wz] in the base frame, m/s then rad/s
};

/// Bits of `CommandPacket::flags`.
namespace command_flags {
inline constexpr std::uint16_t kClamped = 1U << 0;    ///< telos scaled the command to the limits
inline constexpr std::uint16_t kNonFinite = 1U << 1;  ///< telos replaced a NaN/Inf by zero
inline constexpr std::uint16_t kStop = 1U << 2;       ///< the run is ending: hold zero velocity
inline constexpr std::uint16_t kAll = kClamped | kNonFinite | kStop;
}  // namespace command_flags

/// Bits of `StatePacket::status`.
namespace driver_status {
inline constexpr std::uint16_t kWatchdog = 1U << 0;     ///< no valid command in time: arm stopped
inline constexpr std::uint16_t kClamped = 1U << 1;      ///< the driver clamped the last command
inline constexpr std::uint16_t kJointLimit = 1U << 2;   ///< a joint sits at a position limit
inline constexpr std::uint16_t kStopped = 1U << 3;      ///< a stop command is being held
inline constexpr std::uint16_t kUnsupported = 1U << 4;  ///< the last command's mode is unsupported
inline constexpr std::uint16_t kAll = kWatchdog | kClamped | kJointLimit | kStopped | kUnsupported;
}  // namespace driver_status

/// One velocity command for one tick. The arm holds it for one tick only.
struct CommandPacket {
  std::uint16_t flags = 0;     ///< `command_flags` bits
  std::uint32_t sequence = 0;  ///< strictly increasing per sender, starts at 1
  CommandMode mode = CommandMode::kJoint;
  std::int64_t tick = 0;             ///< telos's kernel tick this command belongs to
  std::array<double, 6> velocity{};  ///< rad/s (joint) or m/s, rad/s (Cartesian)
  double gripper_rate = 0.0;         ///< 1/s, fraction of full travel; + closes
  friend bool operator==(const CommandPacket&, const CommandPacket&) = default;
};

/// The driver's report of the arm after one driver tick.
struct StatePacket {
  std::uint16_t status = 0;                ///< `driver_status` bits
  std::uint32_t sequence = 0;              ///< strictly increasing per sender, starts at 1
  std::uint32_t command_sequence = 0;      ///< sequence of the command being applied (0: none yet)
  std::int64_t tick_echo = -1;             ///< tick of that command (-1: none yet)
  std::array<double, 6> joint_angle{};     ///< rad, physical actuator angles (docs/robot.md)
  std::array<double, 6> joint_velocity{};  ///< rad/s, being applied now
  double gripper = 0.0;                    ///< 0 open .. 1 closed
  friend bool operator==(const StatePacket&, const StatePacket&) = default;
};

/// Why a datagram was rejected.
enum class PacketError : std::uint8_t {
  kNone = 0,
  kTooShort,            ///< fewer bytes than the magic and version
  kBadMagic,            ///< not a telos packet of the expected kind
  kUnsupportedVersion,  ///< another protocol version
  kBadLength,           ///< right header, wrong size for this version
  kBadChecksum,         ///< CRC-32 mismatch: corrupted in transit
  kReservedNotZero,     ///< reserved bytes set
  kUnknownFlags,        ///< flag or status bits this version does not define
  kBadMode,             ///< command mode is neither joint nor Cartesian
  kBadSequence,         ///< sequence number 0
  kNonFinite,           ///< a NaN or Inf value
};
inline constexpr int kPacketErrorCount = 11;

/// A short name, e.g. "bad-checksum".
[[nodiscard]] std::string_view packet_error_name(PacketError error);

/// The outcome of parsing one datagram: `packet` is meaningful only when `error == kNone`.
template <class Packet>
struct Parsed {
  Packet packet{};
  PacketError error = PacketError::kNone;
  [[nodiscard]] bool ok() const { return error == PacketError::kNone; }
};

using CommandBytes = std::array<std::uint8_t, kCommandPacketSize>;
using StateBytes = std::array<std::uint8_t, kStatePacketSize>;

/// The wire form of a command. @pre `packet.mode` is a defined mode (aborts otherwise); values
/// are written as they are (the sender sanitizes them first, see arm_limits.hpp).
[[nodiscard]] CommandBytes encode_command(const CommandPacket& packet);
/// The wire form of a state report.
[[nodiscard]] StateBytes encode_state(const StatePacket& packet);
/// Parses a command datagram of any length; never reads outside `bytes`.
[[nodiscard]] Parsed<CommandPacket> parse_command(std::span<const std::uint8_t> bytes);
/// Parses a state datagram of any length; never reads outside `bytes`.
[[nodiscard]] Parsed<StatePacket> parse_state(std::span<const std::uint8_t> bytes);

}  // namespace telos::hardware
