#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "telos/hardware/arm_limits.hpp"
#include "telos/hardware/packet_receiver.hpp"
#include "telos/hardware/protocol.hpp"
#include "telos/models/robot/home_pose.hpp"

namespace telos::hardware {

using JointArray = std::array<double, 6>;

/// The arm after one tick of motion.
struct PlantStep {
  JointArray q{};               ///< joint angles, rad
  JointArray qd{};              ///< joint velocities actually applied, rad/s
  double gripper = 0.0;         ///< 0 open .. 1 closed
  bool at_joint_limit = false;  ///< a bounded joint was stopped at its position limit
};

/// The simulated arm behind a driver: how a tick's command becomes motion.
class ArmPlant {
 public:
  virtual ~ArmPlant() = default;
  /// Joint velocities (rad/s) realising `twist` ([v; w], m/s, rad/s, base frame) from `q` over
  /// one tick of `dt_s`, or nothing if this plant has no resolved-rate model.
  [[nodiscard]] virtual std::optional<JointArray> resolve_twist(const JointArray& q,
                                                                const JointArray& twist,
                                                                double dt_s) const = 0;
  /// The arm after holding `qd` (rad/s, within the speed limits) and `gripper_rate` (1/s) for
  /// `dt_s` from (`q`, `gripper`).
  [[nodiscard]] virtual PlantStep step(const JointArray& q, double gripper, const JointArray& qd,
                                       double gripper_rate, double dt_s) const = 0;
};

/// Joint velocities integrated over each tick, bounded joints stopped at `ArmLimits`' position
/// limits, angles not wrapped; no Cartesian model.
class KinematicPlant final : public ArmPlant {
 public:
  explicit KinematicPlant(ArmLimits limits = {}) : limits_(limits) {}
  [[nodiscard]] std::optional<JointArray> resolve_twist(const JointArray&, const JointArray&,
                                                        double) const override {
    return std::nullopt;
  }
  [[nodiscard]] PlantStep step(const JointArray& q, double gripper, const JointArray& qd,
                               double gripper_rate, double dt_s) const override;

 private:
  ArmLimits limits_;
};

struct ArmDriverOptions {
  ArmLimits limits;
  double dt_s = 0.01;      ///< driver tick, s
  int watchdog_ticks = 2;  ///< zero velocity when no valid command arrived for this many ticks
  /// Start pose, rad: Kinova's home pose (docs/robot.md, "Kinematics").
  JointArray initial_joints = models::kHomePose;
  double initial_gripper = 0.0;  ///< 0 open .. 1 closed
  /// The arm model; must outlive the driver. Null: a `KinematicPlant` with `limits` (which
  /// refuses Cartesian commands, status `kUnsupported`).
  const ArmPlant* plant = nullptr;
};

/// What the driver did, for tests to compare with what was injected and what telos saw.
struct DriverCounters {
  ReceiveCounters commands;          ///< every datagram offered, judged
  std::uint64_t applied = 0;         ///< commands that became the active one
  std::uint64_t superseded = 0;      ///< valid commands replaced by a newer one in the same tick
  std::uint64_t watchdog_trips = 0;  ///< times the watchdog stopped a moving command stream
  std::uint64_t clamped = 0;         ///< applied commands the driver had to scale down
  std::uint64_t unsupported = 0;     ///< Cartesian commands without a resolver
  std::uint64_t stop_commands = 0;   ///< applied commands with the stop flag
  std::int64_t ticks = 0;
  std::int64_t ticks_watchdog = 0;  ///< ticks spent stopped by the watchdog
  std::int64_t ticks_moving = 0;    ///< ticks with any joint velocity applied
  /// Longest run of ticks the arm moved on a command that did not arrive in that tick. With a
  /// watchdog of W ticks it is at most W − 1: this is the safety property tests check.
  std::int64_t max_stale_motion_ticks = 0;
};

/// The driver's side of the safety rules, and a kinematic MICO: it takes command datagrams,
/// drops malformed, duplicated and out-of-order ones, applies the newest valid command once per
/// tick (clamped to the limits), stops the arm when commands stop coming (watchdog) or a stop
/// command arrives, and integrates joint velocities with the joint position limits.
class ArmDriver {
 public:
  /// @pre `dt_s > 0`, `watchdog_ticks >= 1` (aborts otherwise).
  explicit ArmDriver(ArmDriverOptions options);

  /// Judges one command datagram; an accepted one is applied at the next `step`.
  Receipt receive(std::span<const std::uint8_t> datagram);
  /// One driver tick: pick the command, run the watchdog, integrate over `dt_s`.
  void step();
  /// The state report for the tick just stepped (each call takes a new sequence number).
  [[nodiscard]] StatePacket make_state();

  [[nodiscard]] const JointArray& joints() const { return q_; }
  /// The velocity applied during the last step, rad/s.
  [[nodiscard]] const JointArray& applied_velocity() const { return qd_; }
  [[nodiscard]] double gripper() const { return gripper_; }
  /// `driver_status` bits of the last step.
  [[nodiscard]] std::uint16_t status() const { return status_; }
  [[nodiscard]] bool watchdog_active() const { return (status_ & driver_status::kWatchdog) != 0; }
  /// Ticks since the last valid command arrived (0 in the tick it arrived).
  [[nodiscard]] std::int64_t ticks_since_command() const { return ticks_since_fresh_; }
  [[nodiscard]] const std::optional<CommandPacket>& active_command() const { return active_; }
  [[nodiscard]] const DriverCounters& counters() const { return counters_; }
  [[nodiscard]] const ArmDriverOptions& options() const { return options_; }

 private:
  ArmDriverOptions options_;
  KinematicPlant default_plant_;
  const ArmPlant* plant_;
  PacketReceiver<CommandPacket> receiver_{&parse_command};
  std::optional<CommandPacket> active_;
  std::uint64_t accepted_before_step_ = 0;
  std::int64_t ticks_since_fresh_ = 0;
  std::int64_t stale_motion_run_ = 0;
  JointArray q_;
  JointArray qd_{};
  double gripper_;
  double gripper_rate_ = 0.0;
  std::uint16_t status_ = 0;
  std::uint32_t next_sequence_ = 1;
  DriverCounters counters_;
};

}  // namespace telos::hardware
