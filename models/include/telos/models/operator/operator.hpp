#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/models/operator/command_model_state.hpp"
#include "telos/models/operator/control_interface.hpp"
#include "telos/models/operator/delay_line.hpp"
#include "telos/models/operator/device_signal.hpp"
#include "telos/models/operator/intent_schedule.hpp"
#include "telos/models/operator/operator_reference.hpp"

namespace telos::models {

/// No goal label (a log without labels).
inline constexpr std::size_t kNoGoal = std::numeric_limits<std::size_t>::max();

/// What the operator perceives of the plant at a tick (before its own delay is applied).
struct OperatorInput {
  std::int64_t tick = 0;           ///< the kernel tick; consecutive calls advance it by one
  Pose ee_pose;                    ///< the end-effector pose now (base frame)
  Joints joints = Joints::Zero();  ///< the joint configuration now, for replanning (rad)
  double gripper_closure = 0.0;    ///< 0 open … 1 closed
};

/// What the operator is doing at a tick.
enum class OperatorStatus : std::uint8_t {
  kMoving,         ///< commanding the arm in the active mode (or holding still within it)
  kSwitchingMode,  ///< pressing the button / puffing hard, or waiting between presses
  kGrasping,       ///< at the goal, closing the gripper (switching to finger mode first)
  kDone,           ///< the gripper has closed at the intended goal
  kNoReference,    ///< the reference provider found no reference for the current goal
  kLogEnded,       ///< a replayed log has no row for this tick
};

/// "moving", "switching-mode", "grasping", "done", "no-reference", "log-ended".
[[nodiscard]] std::string_view operator_status_name(OperatorStatus status);

/// One tick of an operator.
struct OperatorOutput {
  DeviceSignal signal;                  ///< the raw device signal to feed the interface
  std::size_t intended_goal = kNoGoal;  ///< the true goal at this tick (y_t, docs/model.md)
  OperatorStatus status = OperatorStatus::kMoving;
  bool replanned = false;                          ///< the provider was called at this tick
  ReplanStatus replan_status = ReplanStatus::kOk;  ///< its result when `replanned`
};

/// The pursuit phase of a simulated operator.
enum class OperatorPhase : std::uint8_t { kReach, kGrasp, kDone };

/// The last look-ahead along an operator's reference: the query (the end-effector position the
/// operator saw and its progress hint) and the answer. A reference is immutable, so a query with
/// the same bits (an arm that held still) has the same answer.
struct LookAheadMemo {
  Vec3 position = Vec3::Zero();  ///< the end-effector position looked from (m)
  double progress_hint_m = 0.0;  ///< the progress hint (m)
  ReferenceTarget target;        ///< `OperatorReference::look_ahead` of the two
};

/// Every mutable thing of an operator: a copyable value, sized once (the reference is shared and
/// immutable, so copying the state copies a pointer).
struct OperatorState {
  /// Room for the reaction delay: at dt = 0.01 s, up to 1.27 s.
  static constexpr std::size_t kDelayCapacity = 128;

  IntentSchedule schedule;
  std::int64_t last_tick = -1;
  std::size_t goal = kNoGoal;  ///< the goal the current reference leads to
  std::shared_ptr<const OperatorReference> reference;
  /// The last look-ahead along `reference` (none since it was planned).
  std::optional<LookAheadMemo> look_ahead;
  ReplanStatus plan_status = ReplanStatus::kOk;
  double progress_m = 0.0;
  OperatorPhase phase = OperatorPhase::kReach;
  // A mode switch in progress.
  int presses_left = 0;
  int press_direction = 1;
  std::int64_t press_tick = 0;  ///< ticks into the current press
  // Pulsed on/off input: accumulated duty.
  double pulse_accumulator = 0.0;
  // Band-limited tremor on axes x, y, twist and on pressure; only the channels of the interface
  // in use move on from their stationary start (the others are never read).
  std::array<double, 4> tremor{};
  DelayLine<Pose, kDelayCapacity> seen;  ///< observed end-effector poses, one per tick
  CommandModelState model;               ///< the command model's own memory
};

/// The source of raw device signals: a simulated operator, a replayed log, later a real device.
/// Const: `step` reads its arguments and writes only `state`.
class Operator {
 public:
  virtual ~Operator() = default;

  /// The state at the start of a trial. May draw from `rng` (e.g. the intent schedule).
  [[nodiscard]] virtual OperatorState initial_state(RandomStream& rng) const = 0;
  /// One tick: looks at the plant (`input`) and at the interface's display (`display`: active
  /// mode, lock), replans through `references` when its intent changes, and returns the raw
  /// device signal for `interface`. Draws its noise from `rng` (the operator's own stream).
  /// @pre `input.tick` is `state->last_tick + 1` (checked); `interface` and `display` are the
  /// ones the signal will be fed to. Allocates nothing except when it replans.
  [[nodiscard]] virtual OperatorOutput step(const OperatorInput& input,
                                            const ControlInterface& interface,
                                            const InterfaceState& display,
                                            const ReferenceProvider& references,
                                            OperatorState* state, RandomStream& rng) const = 0;
};

/// The start of a replaying operator's tick: checks the once-per-tick contract
/// (`input.tick == state->last_tick + 1`, aborting otherwise), records the tick in `state` and
/// returns an output labelled with the schedule's goal at that tick.
[[nodiscard]] OperatorOutput begin_scheduled_tick(const OperatorInput& input,
                                                  OperatorState* state);

}  // namespace telos::models
