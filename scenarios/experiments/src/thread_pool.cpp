#include "telos/scenarios/thread_pool.hpp"

#include <algorithm>
#include <string>
#include <system_error>

#include "telos/core/input_error.hpp"

namespace telos::scenarios {

ThreadPool::ThreadPool(std::size_t threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  workers_.reserve(threads);
  try {
    for (std::size_t i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
  } catch (const std::system_error& e) {
    // The system refused a thread (a process limit, memory): stop the ones started, then say so.
    const std::size_t started = workers_.size();
    stop_and_join();
    throw InputError({"--threads"}, "could not start " + std::to_string(threads) +
                                        " threads (the system refused thread " +
                                        std::to_string(started + 1) + ": " + e.what() +
                                        "); ask for fewer");
  }
}

ThreadPool::~ThreadPool() { stop_and_join(); }

void ThreadPool::stop_and_join() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& worker : workers_) worker.join();
}

void ThreadPool::submit(std::function<void()> job) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(job));
  }
  wake_.notify_one();
}

std::size_t ThreadPool::cancel_pending() {
  std::size_t dropped = 0;
  {
    std::lock_guard lock(mutex_);
    dropped = queue_.size();
    queue_.clear();
  }
  idle_.notify_all();
  return dropped;
}

void ThreadPool::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return queue_.empty() && running_ == 0; });
}

void ThreadPool::work() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, and everything queued has run
    auto job = std::move(queue_.front());
    queue_.pop_front();
    ++running_;
    lock.unlock();
    job();
    lock.lock();
    --running_;
    if (queue_.empty() && running_ == 0) idle_.notify_all();
  }
}

}  // namespace telos::scenarios
