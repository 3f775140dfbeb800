#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "telos/scenarios/trial_status.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// What one trial reports to a sweep or a study: how it ended and every metric, by name.
struct TrialOutcome {
  TrialStatus status;  ///< how the trial ended (trial_status.hpp)
  /// Every metric as (name, value), in a fixed order for a given scenario: per estimator
  /// "<estimator>.<metric>" (docs/model.md) and task ones ("task.time_s", "task.mode_switches", …).
  std::vector<std::pair<std::string, double>> metrics;
};

/// Runs trials of one scenario. Made once per sweep (loading the scenario and planning its
/// references before trials fan out), then `run` is called from many threads at once.
class TrialRunner {
 public:
  virtual ~TrialRunner() = default;
  /// Runs one trial of the scenario with `cell` overrides applied on top of the scenario's own
  /// values, seeded with `seed`. Thread-safe; the same arguments give the same outcome.
  /// Throws `telos::InputError` when an override is invalid.
  [[nodiscard]] virtual TrialOutcome run(const std::vector<Override>& cell,
                                         std::uint64_t seed) const = 0;
  /// A hash of the scenario's content (after the base overrides), identifying the sweep's input.
  [[nodiscard]] virtual std::string scenario_hash() const = 0;
};

/// A runner for the scenario file at `path` with `overrides` applied (the `--set` values).
/// Throws `telos::InputError` for a bad scenario.
[[nodiscard]] std::unique_ptr<TrialRunner> make_trial_runner(
    const std::filesystem::path& path, const std::vector<Override>& overrides);

/// Makes the runner of a scenario file with its `--set` overrides: what a sweep command calls
/// once per sweep. `make_trial_runner` for real scenario files; a test passes its own.
using TrialRunnerFactory = std::function<std::unique_ptr<TrialRunner>(
    const std::filesystem::path& path, const std::vector<Override>& overrides)>;

}  // namespace telos::scenarios
