#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace telos::scenarios {

/// How to merge shard databases.
struct MergeOptions {
  /// Merge even when some (cell, trial) of the sweep is in no input; the report lists them.
  bool allow_incomplete = false;
  std::string version = "unknown";  ///< recorded in a new output database's `sweep` row
  std::size_t max_batch = 4096;     ///< most trials per transaction while writing the output
};

/// What a merge did.
struct MergeReport {
  std::string id;                     ///< the sweep id every input holds
  std::size_t total = 0;              ///< cells × trials of the sweep
  std::size_t written = 0;            ///< trials copied into the output by this merge
  std::size_t already_in_output = 0;  ///< input trials skipped because the output held them
  std::vector<std::pair<std::size_t, std::size_t>> missing;  ///< (cell, trial) in no input
};

/// Joins the shard databases `inputs` (see `SweepShard`) into `output`, which is created when
/// absent. Every input must hold the same sweep (same `SweepSpec::id()`), and so must `output`
/// when it exists; trials `output` already holds are kept and skipped in the inputs, so an
/// interrupted merge can be re-run. The merged `cells`, `trials` and `metrics` tables equal
/// those of a single-process run of the whole sweep. Checks everything before writing: throws
/// `telos::InputError` naming the files when an input is not a sweep database, when two files
/// hold different sweeps, when a (cell, trial) is in two inputs (listing such keys), when
/// `output` is also an input, or, unless `options.allow_incomplete`, when some (cell, trial)
/// is in no input (listing them). @pre !inputs.empty().
MergeReport merge_databases(const std::filesystem::path& output,
                            std::span<const std::filesystem::path> inputs,
                            const MergeOptions& options = {});

/// "cell 0 trial 1, cell 2 trial 0, … and 7 more": at most `shown` keys of `keys`.
[[nodiscard]] std::string describe_trial_keys(
    std::span<const std::pair<std::size_t, std::size_t>> keys, std::size_t shown = 8);

}  // namespace telos::scenarios
