#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "telos/hardware/arm_limits.hpp"
#include "telos/hardware/robot_link.hpp"
#include "telos/hardware/state_check.hpp"

namespace telos::hardware {

/// Why a hardware-in-the-loop run ended.
enum class HilStop : std::uint8_t {
  kRunning,            ///< not ended yet
  kCompleted,          ///< the trial finished (duration reached, or the controller said so)
  kControllerFailed,   ///< the controller (kernel) failed; its message says why
  kNoDriver,           ///< no state ever arrived from the driver
  kMissingState,       ///< no fresh state for more than `missing_state_ticks` ticks
  kDriverUnreachable,  ///< the transport says nothing listens (driver killed) and state stopped
  kStaleState,         ///< the newest state echoes a command more than `stale_state_ticks` old
  kFellBehind,         ///< the pacer lost more than its `max_ticks_behind` ticks
  kBadState,           ///< the driver reported an impossible state (see state_check.hpp)
  kInterrupted,        ///< a stop signal (SIGINT, SIGTERM, SIGHUP) ended the run
};

/// "completed", "missing-state", … as written in reports.
[[nodiscard]] std::string_view hil_stop_name(HilStop stop);

/// Anomalies a run can observe without (necessarily) ending; one bit each in `Bridge::faults()`.
enum class HilFault : std::uint8_t {
  kStateLoss,          ///< state sequence numbers skipped
  kDuplicateState,     ///< a state datagram arrived twice
  kOutOfOrderState,    ///< a state datagram arrived after a newer one
  kCorruptState,       ///< a state datagram failed parsing (checksum, magic, length, …)
  kStateLatency,       ///< a state older than `latency_warning_ticks`
  kMissingState,       ///< two or more ticks in a row passed without a fresh state
  kDriverWatchdog,     ///< the driver reported its watchdog stopped the arm
  kDriverUnreachable,  ///< the transport reported the driver unreachable
  kCommandClamped,     ///< a command was scaled down to the arm's limits
  kNonFiniteCommand,   ///< a NaN/Inf command was replaced by zero
  kOverrun,            ///< a tick started later than the pacer's threshold
  kFellBehind,         ///< the pacer stopped the run
  kInputDevice,        ///< the input device failed (set by the caller)
  kBadState,           ///< a state with impossible values (out of range, non-finite, unknown bits)
  kCollision,          ///< a commanded motion would have collided and was replaced by zero
};
inline constexpr int kHilFaultCount = 15;

/// "state-loss", "driver-watchdog", … as written in reports.
[[nodiscard]] std::string_view hil_fault_name(HilFault fault);

struct BridgeOptions {
  ArmLimits limits;                        ///< enforced on every command sent
  CommandMode mode = CommandMode::kJoint;  ///< what `send` values mean
  /// End the run when no fresh state arrived for more than this many consecutive ticks.
  std::int64_t missing_state_ticks = 10;
  /// End the run when no state arrived at all within this many ticks of the start.
  std::int64_t first_state_timeout_ticks = 100;
  /// End the run when the newest state echoes a command older than this many ticks (0: never).
  std::int64_t stale_state_ticks = 25;
  /// Record `kStateLatency` when a state's age exceeds this many ticks.
  std::int64_t latency_warning_ticks = 5;
  /// Zero-velocity stop commands sent when the run ends (UDP may lose one).
  int stop_repeats = 3;
  /// A state outside these ranges ends the run as `kBadState` (the arm's joint limits).
  StateRanges state_ranges;
};

/// What the bridge saw over a run.
struct BridgeReport {
  std::uint64_t commands = 0;    ///< commands passed to the link (stop commands included)
  std::uint64_t clamped = 0;     ///< commands scaled to the limits
  std::uint64_t non_finite = 0;  ///< commands replaced by zero
  std::uint64_t stop_commands = 0;
  std::int64_t ticks_without_state = 0;      ///< ticks with no fresh state, in total
  std::int64_t max_ticks_without_state = 0;  ///< longest run of them
  std::int64_t max_state_age_ticks = 0;      ///< largest tick − tick_echo seen
  std::uint64_t watchdog_states = 0;         ///< fresh states with the driver's watchdog bit set
};

/// The per-tick state exchange with a robot driver, with telos's side of the safety rules:
/// every command is finite and within the limits, missing or stale state is a fault that ends
/// the run, and the run always ends with zero-velocity stop commands.
///
/// Per tick: `begin_tick` (plant phase: take the newest state, check the link and the state's
/// values), then `send` (integrate phase). Allocates nothing per tick. A bridge that sent any
/// command and is destroyed without `finish` (an exception unwinding past the loop) sends the
/// stop commands from its destructor.
class Bridge {
 public:
  /// `link` must outlive the bridge.
  Bridge(RobotLink& link, BridgeOptions options);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  /// Polls the link for tick `tick` (kernel ticks, consecutive from 0). Returns the fresh state if
  /// one arrived; `stop()` tells whether the run must end now.
  std::optional<StatePacket> begin_tick(std::int64_t tick);
  /// Makes the command safe and sends it as tick `tick`'s command. Ignored once stopped.
  void send(std::int64_t tick, const std::array<double, 6>& velocity, double gripper_rate);
  /// Ends the run: records `reason` (unless one is recorded already) and sends the stop commands.
  /// Idempotent.
  void finish(std::int64_t tick, HilStop reason);

  /// Why the run must end, or `kRunning`.
  [[nodiscard]] HilStop stop() const { return stop_; }
  /// The newest accepted state, if any.
  [[nodiscard]] const std::optional<StatePacket>& latest_state() const { return latest_; }
  /// The last command handed to the link (after `make_safe`).
  [[nodiscard]] const CommandPacket& last_command() const { return last_command_; }
  /// Bit `i` set: `HilFault(i)` was observed.
  [[nodiscard]] std::uint32_t faults() const { return faults_; }
  [[nodiscard]] bool has_fault(HilFault f) const {
    return (faults_ & (1U << static_cast<unsigned>(f))) != 0;
  }
  /// Records a fault observed outside the bridge (input device, pacer).
  void note_fault(HilFault f) { faults_ |= 1U << static_cast<unsigned>(f); }
  [[nodiscard]] const BridgeReport& report() const { return report_; }
  /// What was wrong with the state that ended the run as `kBadState` (`kNone` otherwise).
  [[nodiscard]] const StateVerdict& bad_state() const { return bad_state_; }
  [[nodiscard]] const BridgeOptions& options() const { return options_; }
  [[nodiscard]] RobotLink& link() { return *link_; }
  [[nodiscard]] const RobotLink& link() const { return *link_; }

 private:
  void transmit(std::int64_t tick, const SafeCommand& safe, std::uint16_t extra_flags);
  void reject_state(const StateVerdict& verdict);

  RobotLink* link_;
  BridgeOptions options_;
  HilStop stop_ = HilStop::kRunning;
  std::optional<StatePacket> latest_;
  CommandPacket last_command_;
  std::uint32_t next_sequence_ = 1;
  std::int64_t ticks_since_state_ = 0;
  std::int64_t last_tick_ = 0;
  bool finished_ = false;
  StateVerdict bad_state_;
  std::uint32_t faults_ = 0;
  BridgeReport report_;
};

}  // namespace telos::hardware
