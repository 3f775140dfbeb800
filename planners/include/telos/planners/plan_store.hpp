#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "telos/planners/plan_request.hpp"

namespace telos::planners {

struct PlanKey;

/// Reference plans kept on disk between processes, one file per plan, so that a process whose
/// plans are cached does no planning at all. A file is named after its key and holds the key,
/// the build's identity (the telos version and the size and modification time of the binary
/// holding this code and of the planner module it would plan with, `planner_module.hpp`, so a
/// rebuilt planner never reads an older build's plans) and a checksum of
/// its contents; a file whose key, build or checksum does not match is never used (it is reported
/// on stderr in one line and replaced by the next save). A plan read back is the very
/// trajectory that was planned: the file holds its waypoints, their times and every tick's
/// sample (configuration, end-effector pose, arc length) as the planner computed them, read back
/// bit for bit (`ReferenceTrajectory::restore`) with no forward kinematics.
///
/// Where: `$TELOS_PLAN_CACHE` when set (the value `off` disables the store), else
/// `$XDG_CACHE_HOME/telos/plans`, else `$HOME/.cache/telos/plans`; nothing when none is set.
/// Writes go to a temporary file in the same folder, renamed over the final name, so concurrent
/// processes never read half a file.
class PlanStore {
 public:
  /// A store in `directory` (created on the first save).
  explicit PlanStore(std::filesystem::path directory);

  /// The store the environment names (see the class comment), or null when disabled.
  [[nodiscard]] static std::shared_ptr<const PlanStore> from_environment();
  /// Disables the store for this process and the processes it starts (sets
  /// `TELOS_PLAN_CACHE=off`). Call it before planning starts (while parsing arguments).
  static void disable_for_process();
  /// The folder `from_environment` would use, or nothing when the store is disabled.
  [[nodiscard]] static std::optional<std::filesystem::path> environment_directory();

  /// The plan filed under `key` for `request`, or nothing when there is none or it is unusable.
  [[nodiscard]] std::optional<PlanResult> load(const PlanKey& key,
                                               const PlanRequest& request) const;
  /// Files `result` under `key`. Failures to write are reported on stderr and otherwise ignored
  /// (the plan is simply planned again next time).
  void save(const PlanKey& key, const PlanResult& result) const;

  /// The file a plan of `key` is stored in.
  [[nodiscard]] std::filesystem::path path(const PlanKey& key) const;
  [[nodiscard]] const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path directory_;
};

}  // namespace telos::planners
