#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace telos::scenarios {

/// A fixed set of worker threads running submitted jobs in submission order (FIFO). Jobs must
/// not throw (a job that throws terminates the program): catch inside the job.
class ThreadPool {
 public:
  /// Starts `threads` workers; 0 means `std::thread::hardware_concurrency()` (at least 1).
  /// Throws `telos::InputError` located at `--threads` when the system refuses a thread (the
  /// threads already started are stopped first).
  explicit ThreadPool(std::size_t threads = 0);
  /// Runs every job still queued, then joins the workers.
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Queues `job` to run on some worker.
  void submit(std::function<void()> job);
  /// Drops every job that has not started yet; returns how many were dropped.
  std::size_t cancel_pending();
  /// Blocks until the queue is empty and no job is running.
  void wait_idle();
  /// The number of worker threads.
  [[nodiscard]] std::size_t size() const { return workers_.size(); }

 private:
  void work();
  void stop_and_join();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  std::deque<std::function<void()>> queue_;
  std::size_t running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace telos::scenarios
