#pragma once

#include <cstdint>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "telos/planners/plan_request.hpp"
#include "telos/planners/plan_store.hpp"
#include "telos/planners/reference_planner.hpp"

namespace telos::planners {

/// Where a cached plan is filed: the scene's content hash and the request's digest (which covers
/// the goal, the start, the seed and every planner option).
struct PlanKey {
  std::uint64_t scene = 0;
  std::uint64_t request = 0;
  friend auto operator<=>(const PlanKey&, const PlanKey&) = default;
};

/// Plans computed once and shared: a sweep asks for the same (scene, goal, start, seed) in every
/// trial and gets the one result. Thread-safe; a request being planned on one thread makes
/// others asking for it wait for that result instead of planning again. With a `PlanStore`, a
/// plan missing in memory is first looked up on disk, and a plan computed is saved there.
class PlanCache {
 public:
  /// A cache in memory only (`store` null) or backed by `store`.
  explicit PlanCache(std::shared_ptr<const PlanStore> store = nullptr) : store_(std::move(store)) {}

  /// The cached result for `request` in `planner`'s scene, planning it first if needed.
  /// Throws what `ReferencePlanner::plan` throws (nothing is cached then).
  [[nodiscard]] std::shared_ptr<const PlanResult> get(const ReferencePlanner& planner,
                                                      const PlanRequest& request);
  /// The cached result, or null when it has not been planned.
  [[nodiscard]] std::shared_ptr<const PlanResult> find(const PlanKey& key) const;
  /// The key of `request` in `planner`'s scene.
  [[nodiscard]] static PlanKey key(const ReferencePlanner& planner, const PlanRequest& request);

  [[nodiscard]] std::size_t size() const;
  /// How many `get` calls planned (the rest were served from the cache).
  [[nodiscard]] std::size_t plans_computed() const;
  /// How many `get` calls were served from the on-disk store.
  [[nodiscard]] std::size_t plans_loaded() const;

 private:
  using Entry = std::shared_future<std::shared_ptr<const PlanResult>>;
  mutable std::mutex mutex_;
  std::map<PlanKey, Entry> entries_;
  std::shared_ptr<const PlanStore> store_;
  std::size_t computed_ = 0;
  std::size_t loaded_ = 0;
};

}  // namespace telos::planners
