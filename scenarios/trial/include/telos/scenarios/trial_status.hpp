#pragma once
/// @file How a trial ended, as a kind plus a message. Files (summaries, the `trials` table of a
/// results database, MPI messages) keep the documented text; `to_string` and
/// `parse_trial_status` convert at that boundary and nowhere else:
///
///     goal-reached        the gripper closed at the intended goal (`models::task_complete`)
///     time-limit          the trial ran to `trial.time_limit_s` without completing
///     interrupted         a stop signal (SIGINT, SIGTERM, SIGHUP) ended a hardware run
///     stopped: <why>      a stop condition other than completion ended the trial (a monitor,
///                         a stop predicate, a component that asked to end the run)
///     failed: <why>       a component failed (e.g. no reference to the goal, a hardware fault)
///     error: <what>       the trial runner threw (a sweep stores the trial and goes on)

#include <cstdint>
#include <string>
#include <string_view>

namespace telos::scenarios {

/// The end of one trial: what kind of end, and (for the last three kinds) why.
struct TrialStatus {
  enum class Kind : std::uint8_t {
    kGoalReached,  ///< "goal-reached"
    kTimeLimit,    ///< "time-limit"
    kInterrupted,  ///< "interrupted"
    kStopped,      ///< "stopped: <message>"
    kFailed,       ///< "failed: <message>"
    kError,        ///< "error: <message>"
  };
  Kind kind = Kind::kTimeLimit;
  std::string message;  ///< empty for goal-reached, time-limit and interrupted

  [[nodiscard]] static TrialStatus goal_reached() { return {Kind::kGoalReached, {}}; }
  [[nodiscard]] static TrialStatus time_limit() { return {Kind::kTimeLimit, {}}; }
  [[nodiscard]] static TrialStatus interrupted() { return {Kind::kInterrupted, {}}; }
  [[nodiscard]] static TrialStatus stopped(std::string why) { return {Kind::kStopped, why}; }
  [[nodiscard]] static TrialStatus failed(std::string why) { return {Kind::kFailed, why}; }
  [[nodiscard]] static TrialStatus error(std::string what) { return {Kind::kError, what}; }

  friend bool operator==(const TrialStatus&, const TrialStatus&) = default;
};

/// The documented text of `status` (see the file comment), e.g. "failed: operator: no reference".
[[nodiscard]] std::string to_string(const TrialStatus& status);

/// The status whose text is `text`, the inverse of `to_string`. Throws `telos::InputError`
/// naming `where` (a file, table or message) when `text` is none of the documented forms.
[[nodiscard]] TrialStatus parse_trial_status(std::string_view text, const std::string& where);

}  // namespace telos::scenarios
