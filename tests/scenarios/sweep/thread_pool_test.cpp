#include "telos/scenarios/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace telos::scenarios {
namespace {

TEST(ThreadPool, RunsEveryJobOnce) {
  std::atomic<int> sum{0};
  {
    ThreadPool pool(2);
    EXPECT_EQ(pool.size(), 2u);
    for (int i = 1; i <= 100; ++i) pool.submit([&sum, i] { sum += i; });
    pool.wait_idle();
    EXPECT_EQ(sum.load(), 5050);  // 1 + … + 100
  }
}

// Two workers run two jobs at once: each of the first two jobs waits until the other has started,
// which only a second worker can make happen. Bounded: a pool that ran them one after the other
// would time out after 10 s and fail instead of hanging. (Counting the threads that happened to
// run 100 short jobs depends on the scheduler: on a loaded machine one worker may take them all.)
TEST(ThreadPool, TwoWorkersRunTwoJobsAtOnce) {
  std::mutex mutex;
  std::condition_variable both_started;
  int started = 0;
  std::set<std::thread::id> threads;
  std::atomic<int> met{0};
  {
    ThreadPool pool(2);
    for (int i = 0; i < 2; ++i) {
      pool.submit([&] {
        std::unique_lock lock(mutex);
        threads.insert(std::this_thread::get_id());
        ++started;
        both_started.notify_all();
        if (both_started.wait_for(lock, std::chrono::seconds(10), [&] { return started == 2; })) {
          ++met;
        }
      });
    }
    pool.wait_idle();
  }
  EXPECT_EQ(met.load(), 2);
  EXPECT_EQ(threads.size(), 2u);
}

TEST(ThreadPool, OneWorkerRunsJobsInSubmissionOrder) {
  std::vector<int> order;
  ThreadPool pool(1);
  for (int i = 0; i < 20; ++i) pool.submit([&order, i] { order.push_back(i); });
  pool.wait_idle();
  std::vector<int> expected(20);
  for (int i = 0; i < 20; ++i) expected[static_cast<std::size_t>(i)] = i;
  EXPECT_EQ(order, expected);
}

TEST(ThreadPool, CancelDropsJobsThatHaveNotStarted) {
  std::atomic<int> ran{0};
  std::atomic<bool> started{false};
  std::atomic<bool> release{false};
  ThreadPool pool(1);
  pool.submit([&] {
    started = true;
    while (!release) std::this_thread::yield();
    ++ran;
  });
  for (int i = 0; i < 10; ++i) pool.submit([&] { ++ran; });
  while (!started) std::this_thread::yield();  // the first job holds the only worker
  EXPECT_EQ(pool.cancel_pending(), 10u);
  release = true;
  pool.wait_idle();
  EXPECT_EQ(ran.load(), 1);
}

TEST(ThreadPool, ZeroMeansHardwareConcurrency) {
  const ThreadPool pool(0);
  EXPECT_EQ(pool.size(), std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace
}  // namespace telos::scenarios
