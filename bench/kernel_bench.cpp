// Kernel overhead per tick with 10 trivial components (and with a trace row recorded).
#include <benchmark/benchmark.h>

#include <memory>

#include "telos/core/kernel.hpp"

namespace {

struct Counters {
  std::array<std::int64_t, 10> n{};
};

class Trivial final : public telos::Component<Counters> {
 public:
  explicit Trivial(int id)
      : telos::Component<Counters>("c" + std::to_string(id),
                                   static_cast<telos::Phase>(id % telos::kPhaseCount)),
        id_(static_cast<std::size_t>(id)) {}
  telos::UpdateStatus update(const telos::Context<Counters>&, Counters& state,
                             telos::RandomStream&) const override {
    ++state.n[id_];
    return telos::UpdateStatus::ok();
  }
  void declare_columns(std::vector<telos::TraceColumn>* columns) const override {
    columns->push_back({name(), "", ""});
  }
  void record(const telos::Context<Counters>& ctx, telos::TraceRow& row) const override {
    row.add(ctx.state().n[id_]);
  }

 private:
  std::size_t id_;
};

class NullSink final : public telos::TraceSink {
 public:
  void begin(std::span<const telos::TraceColumn>) override {}
  void write_row(std::span<const telos::TraceValue> row) override {
    benchmark::DoNotOptimize(row.data());
  }
};

telos::Kernel<Counters> make_kernel() {
  telos::Kernel<Counters> kernel;
  for (int i = 0; i < 10; ++i) kernel.add(std::make_unique<Trivial>(i));
  return kernel;
}

void BM_KernelTick10Components(benchmark::State& state) {
  const auto kernel = make_kernel();
  auto ctx = kernel.make_context({});
  for (auto _ : state) {
    auto status = kernel.step(ctx);
    benchmark::DoNotOptimize(status);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_KernelTick10Components);

void BM_KernelTick10ComponentsRecorded(benchmark::State& state) {
  const auto kernel = make_kernel();
  auto ctx = kernel.make_context({});
  NullSink sink;
  kernel.begin_trace(sink);
  for (auto _ : state) {
    auto status = kernel.step(ctx, &sink);
    benchmark::DoNotOptimize(status);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_KernelTick10ComponentsRecorded);

}  // namespace
