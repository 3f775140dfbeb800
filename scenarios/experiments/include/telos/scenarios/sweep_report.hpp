#pragma once

#include <cstddef>
#include <string>

namespace telos::scenarios {

/// What a sweep run did.
struct SweepReport {
  std::string id;                ///< the sweep id
  std::size_t total = 0;         ///< cells × trials (of the shard, for a shard run)
  std::size_t already_done = 0;  ///< trials stored before this run (skipped)
  std::size_t ran = 0;           ///< trials run and stored by this run
  std::size_t errored = 0;       ///< of `ran`, trials whose runner threw (status "error: …")
  std::size_t transactions = 0;  ///< commits made by this run
  /// A `StopSignal` asked to stop: the trials that had started were finished and stored, the
  /// others were not run (the next run resumes them).
  bool interrupted = false;
};

}  // namespace telos::scenarios
