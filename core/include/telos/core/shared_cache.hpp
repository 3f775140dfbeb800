#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

namespace telos {

/// Immutable values shared between threads by a text key: a sweep's simulation per cell, a
/// study's planned references per scenario file. Values are built by the caller outside the lock,
/// so two threads may build the same key; the first one stored wins and both get it (a value is
/// a function of its key, so either is the same).
template <typename T>
class SharedCache {
 public:
  /// The value stored under `key`, or null.
  [[nodiscard]] std::shared_ptr<const T> find(const std::string& key) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = values_.find(key);
    return it == values_.end() ? nullptr : it->second;
  }

  /// Stores `value` under `key` unless a value is there already; returns the stored value.
  std::shared_ptr<const T> insert(const std::string& key, std::shared_ptr<const T> value) {
    const std::lock_guard<std::mutex> lock(mutex_);
    return values_.emplace(key, std::move(value)).first->second;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const T>> values_;
};

}  // namespace telos
