// A kernel tick allocates no heap memory: this binary counts every global operator new.
#include <gtest/gtest.h>

// GCC 12 flags a malloc-based operator new replacement as mismatched under the sanitizers.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <atomic>
#include <cstdlib>
#include <new>

#include "core/toy_system.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace telos {
namespace {

class CountingSink final : public TraceSink {
 public:
  void begin(std::span<const TraceColumn>) override {}
  void write_row(std::span<const TraceValue> row) override {
    for (const auto& cell : row) {
      if (const auto* d = std::get_if<double>(&cell)) sum_ += *d;
    }
  }
  double sum_ = 0.0;
};

TEST(KernelAllocation, ATickWithTenComponentsAllocatesNothing) {
  const auto kernel = testing::make_walks(10);
  auto ctx = kernel.make_context({}, {1, 0});
  CountingSink sink;
  kernel.begin_trace(sink);
  kernel.step(ctx, &sink);  // warm-up
  const long before = g_allocations.load();
  for (int i = 0; i < 1000; ++i) kernel.step(ctx, &sink);
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_EQ(ctx.tick(), 1001);
  EXPECT_NE(sink.sum_, 0.0);
}

TEST(KernelAllocation, TheCounterSeesAnAllocation) {
  const long before = g_allocations.load();
  auto* p = new int(3);
  const long after = g_allocations.load();
  delete p;
  EXPECT_EQ(after - before, 1);
}

}  // namespace
}  // namespace telos
