// A kernel tick allocates no heap memory: this binary counts every global operator new.
#include <gtest/gtest.h>

#include "core/toy_system.hpp"
#include "support/counting_new.hpp"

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
  const long before = telos::test::allocation_count();
  for (int i = 0; i < 1000; ++i) kernel.step(ctx, &sink);
  const long after = telos::test::allocation_count();
  EXPECT_EQ(after - before, 0);
  EXPECT_EQ(ctx.tick(), 1001);
  EXPECT_NE(sink.sum_, 0.0);
}

}  // namespace
}  // namespace telos
