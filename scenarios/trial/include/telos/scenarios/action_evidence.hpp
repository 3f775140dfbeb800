#pragma once
// Whether labelled logs can identify RBII-2's rationality index β (docs/model.md). β scales only
// the action source's log-likelihood −β ā(g); a step tells β apart from another value only when
// it has an action sample whose angles differ between goals. Logs of idle input, of finger mode
// only, or of a single such step leave the fitted β at whatever the search started from.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "telos/models/inference/step_features.hpp"

namespace telos::scenarios {

/// The fewest informative action samples a fit of β accepts.
inline constexpr std::size_t kMinInformativeActionSamples = 2;

/// What a set of logs says about β.
struct ActionEvidence {
  std::size_t steps = 0;        ///< inference steps seen
  std::size_t samples = 0;      ///< of those, steps with an action sample
  std::size_t informative = 0;  ///< of those, samples whose angles differ between goals

  /// Adds the steps of one log.
  void add(std::span<const models::StepFeatures> features);
  /// Why these logs cannot identify β ("N of M steps ...; at least K needed"), or nothing when
  /// they hold at least `kMinInformativeActionSamples` informative samples.
  [[nodiscard]] std::optional<std::string> problem() const;
  /// Throws `telos::InputError` with `problem()`, located at the logs ("a.csv", or "a.csv (and
  /// N more logs)"), when there is one.
  void require_identifiable(const std::vector<std::string>& logs) const;
};

}  // namespace telos::scenarios
