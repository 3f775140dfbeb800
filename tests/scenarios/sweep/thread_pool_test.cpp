#include "telos/scenarios/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>

namespace telos::scenarios {
namespace {

TEST(ThreadPool, RunsEveryJobOnce) {
  std::atomic<int> sum{0};
  std::mutex mutex;
  std::set<std::thread::id> threads;
  {
    ThreadPool pool(2);
    EXPECT_EQ(pool.size(), 2u);
    for (int i = 1; i <= 100; ++i) {
      pool.submit([&, i] {
        sum += i;
        std::this_thread::sleep_for(std::chrono::microseconds(50));
        std::lock_guard lock(mutex);
        threads.insert(std::this_thread::get_id());
      });
    }
    pool.wait_idle();
    EXPECT_EQ(sum.load(), 5050);  // 1 + … + 100
  }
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
