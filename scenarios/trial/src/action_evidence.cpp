#include "telos/scenarios/action_evidence.hpp"

#include <algorithm>

#include "telos/core/input_error.hpp"

namespace telos::scenarios {

void ActionEvidence::add(std::span<const models::StepFeatures> features) {
  for (const auto& f : features) {
    ++steps;
    if (!f.action_valid || f.angle.empty()) continue;
    ++samples;
    const auto [lo, hi] = std::minmax_element(f.angle.begin(), f.angle.end());
    // Angles equal for every goal shift each goal's log-likelihood alike: normalised away.
    if (*hi - *lo > 1e-12) ++informative;
  }
}

std::optional<std::string> ActionEvidence::problem() const {
  if (informative >= kMinInformativeActionSamples) return std::nullopt;
  return "the logs cannot identify beta: " + std::to_string(informative) + " of " +
         std::to_string(steps) + " steps carry an action sample that tells the goals apart (" +
         std::to_string(samples) + " with any action sample; at least " +
         std::to_string(kMinInformativeActionSamples) +
         " needed: idle input and finger mode carry none)";
}

void ActionEvidence::require_identifiable(const std::vector<std::string>& logs) const {
  const auto what = problem();
  if (!what) return;
  std::string where = logs.empty() ? std::string("logs") : logs.front();
  if (logs.size() > 1) where += " (and " + std::to_string(logs.size() - 1) + " more logs)";
  throw InputError({where}, *what);
}

}  // namespace telos::scenarios
