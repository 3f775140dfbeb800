#pragma once

#include <cstdint>
#include <numbers>
#include <string>
#include <string_view>

#include "telos/hardware/protocol.hpp"
#include "telos/models/robot/joint_limits.hpp"

namespace telos::hardware {

/// What makes a state report impossible for a MICO. A state that passed the checksum and still
/// carries one of these comes from a broken driver or sensor, never from transit corruption.
enum class StateProblem : std::uint8_t {
  kNone,
  kNonFinite,        ///< a NaN or infinite value (rejected by the parser, counted by the link)
  kUnknownStatus,    ///< status bits protocol version 1 does not define (likewise)
  kJointOutOfRange,  ///< an angle beyond its joint's range (see `StateRanges`)
  kJointSpeed,       ///< a joint velocity beyond what the arm can do (see `StateRanges`)
  kGripper,          ///< a gripper closure outside [0, 1] (see `StateRanges`)
};

/// "non-finite", "joint-out-of-range", … as written in reports.
[[nodiscard]] std::string_view state_problem_name(StateProblem problem);

/// The ranges a reported state must lie in: the model's joint limits (one definition,
/// models::JointLimits) widened by small tolerances, since a real sensor can read a hair past a
/// limit the arm stops at.
struct StateRanges {
  models::JointLimits limits;
  /// A bounded joint (j2, j3) may read this far past its position limit, rad (1°).
  double bounded_tolerance_rad = models::deg_to_rad(1.0);
  /// A continuous joint (j1, j4, j5, j6) must lie within ± this, rad: two whole turns either way
  /// (the driver may report an unwrapped angle; −50 rad is eight turns and impossible).
  double continuous_bound_rad = 4.0 * std::numbers::pi;
  /// A joint velocity may be at most this multiple of its speed limit.
  double speed_factor = 1.5;
  /// The gripper closure may read this far outside [0, 1].
  double gripper_tolerance = 0.05;
};

/// The first problem found in a state, with the joint and value it concerns.
struct StateVerdict {
  StateProblem problem = StateProblem::kNone;
  int joint = -1;      ///< 0-based joint index for joint problems, else -1
  double value = 0.0;  ///< the offending value (rad, rad/s or closure)
  [[nodiscard]] bool ok() const { return problem == StateProblem::kNone; }
  /// One line, e.g. "joint-out-of-range: j2 = 0.7 rad, limits [0.855, 5.43] rad". Allocates:
  /// call it when reporting, not per tick.
  [[nodiscard]] std::string describe(const StateRanges& ranges) const;
};

/// Checks a parsed (finite, known-status) state's values against `ranges`. Allocates nothing.
[[nodiscard]] StateVerdict check_state(const StatePacket& state, const StateRanges& ranges);

}  // namespace telos::hardware
