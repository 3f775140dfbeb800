#include "telos/planners/plan_cache.hpp"

namespace telos::planners {

PlanKey PlanCache::key(const ReferencePlanner& planner, const PlanRequest& request) {
  return {planner.model().scene().content_hash(), request_digest(request)};
}

std::shared_ptr<const PlanResult> PlanCache::get(const ReferencePlanner& planner,
                                                 const PlanRequest& request) {
  const PlanKey k = key(planner, request);
  std::unique_lock lock(mutex_);
  if (const auto it = entries_.find(k); it != entries_.end()) {
    const Entry entry = it->second;
    lock.unlock();
    return entry.get();  // waits while another thread is still planning it
  }
  std::promise<std::shared_ptr<const PlanResult>> promise;
  entries_.emplace(k, promise.get_future().share());
  lock.unlock();
  // Plan outside the lock: other keys go on meanwhile.
  try {
    std::optional<PlanResult> loaded;
    if (store_) loaded = store_->load(k, request);
    const bool from_store = loaded.has_value();
    auto result =
        std::make_shared<const PlanResult>(from_store ? std::move(*loaded) : planner.plan(request));
    if (store_ && !from_store) store_->save(k, *result);
    lock.lock();
    ++(from_store ? loaded_ : computed_);
    lock.unlock();
    promise.set_value(result);
    return result;
  } catch (...) {
    lock.lock();
    entries_.erase(k);
    lock.unlock();
    promise.set_exception(std::current_exception());
    throw;
  }
}

std::shared_ptr<const PlanResult> PlanCache::find(const PlanKey& key) const {
  Entry entry;
  {
    const std::lock_guard lock(mutex_);
    const auto it = entries_.find(key);
    if (it == entries_.end()) return nullptr;
    entry = it->second;
  }
  return entry.get();
}

std::size_t PlanCache::size() const {
  const std::lock_guard lock(mutex_);
  return entries_.size();
}

std::size_t PlanCache::plans_computed() const {
  const std::lock_guard lock(mutex_);
  return computed_;
}

std::size_t PlanCache::plans_loaded() const {
  const std::lock_guard lock(mutex_);
  return loaded_;
}

}  // namespace telos::planners
