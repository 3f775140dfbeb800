#include "telos/scenarios/trial_status.hpp"

#include <array>
#include <utility>

#include "telos/core/input_error.hpp"

namespace telos::scenarios {

namespace {

using Kind = TrialStatus::Kind;

// Every kind with its text: the two plain ones exactly, the others as a prefix before the
// message.
constexpr std::array<std::pair<Kind, std::string_view>, 6> kTexts{{
    {Kind::kGoalReached, "goal-reached"},
    {Kind::kTimeLimit, "time-limit"},
    {Kind::kInterrupted, "interrupted"},
    {Kind::kStopped, "stopped: "},
    {Kind::kFailed, "failed: "},
    {Kind::kError, "error: "},
}};

constexpr bool has_message(Kind kind) {
  return kind != Kind::kGoalReached && kind != Kind::kTimeLimit && kind != Kind::kInterrupted;
}

}  // namespace

std::string to_string(const TrialStatus& status) {
  for (const auto& [kind, text] : kTexts) {
    if (kind != status.kind) continue;
    std::string out(text);
    if (has_message(kind)) out += status.message;
    return out;
  }
  return "unknown";  // unreachable: every kind is in kTexts
}

TrialStatus parse_trial_status(std::string_view text, const std::string& where) {
  for (const auto& [kind, form] : kTexts) {
    if (has_message(kind) ? text.starts_with(form) : text == form) {
      return {kind, has_message(kind) ? std::string(text.substr(form.size())) : std::string()};
    }
  }
  throw InputError({where},
                   "expected a trial status (goal-reached, time-limit, interrupted, stopped: …, "
                   "failed: … or error: …), got '" +
                       std::string(text) + "'");
}

}  // namespace telos::scenarios
