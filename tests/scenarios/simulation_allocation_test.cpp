// A whole simulation tick allocates no heap memory: this binary counts every global operator new.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <variant>

#include "support/counting_new.hpp"
#include "support/source_tree.hpp"
#include "telos/core/csv_trace_writer.hpp"
#include "telos/scenarios/simulation.hpp"

namespace telos::scenarios {
namespace {

// Reads every cell, so that a row is really produced, without keeping any (no allocation).
class CountingSink final : public TraceSink {
 public:
  void begin(std::span<const TraceColumn> columns) override { columns_ = columns.size(); }
  void write_row(std::span<const TraceValue> row) override {
    EXPECT_EQ(row.size(), columns_);
    ++rows;
    for (const auto& cell : row) {
      if (!std::holds_alternative<std::monostate>(cell)) ++filled;
    }
  }
  std::size_t columns_ = 0;
  long rows = 0;
  long filled = 0;
};

// Allocations of the ticks after the first (which plans the operator's reference: the one
// allocation a trial makes while it runs, when the operator's goal changes), at most `ticks` of
// them; the tick that ends the trial is not counted (it may compose its status message).
struct Counted {
  long allocations = 0;
  long ticks = 0;
};
Counted count_tick_allocations(const Simulation& sim, Context<SimState>& ctx, TraceSink& sink,
                               int ticks, const std::function<void()>& after_tick = {}) {
  Counted c;
  sim.kernel().begin_trace(sink);
  EXPECT_TRUE(sim.kernel().step(ctx, &sink).running());
  for (int i = 0; i < ticks; ++i) {
    const long before = telos::test::allocation_count();
    const KernelStatus status = sim.kernel().step(ctx, &sink);
    const long after = telos::test::allocation_count();
    if (!status.running()) break;
    c.allocations += after - before;
    ++c.ticks;
    if (after_tick) after_tick();
  }
  return c;
}

// Task 3 (four goals) with RBII-2 assisting, so that every phase does its full work: the plant
// with its collision check, perception, the operator and its interface, the potential field for
// 4 goals, all four estimators (every 10th tick), blending, the controller, the task check and a
// trace row.
TEST(SimulationAllocation, AWholeTickWithFourGoalsAndATraceRowAllocatesNothing) {
  const Simulation sim(load_scenario(
      telos::test::paper_scenario("task3-joystick.yaml"),
      {parse_override("assistance.estimator=rbii-2"), parse_override("operator.goal=jar_right")}));
  ASSERT_EQ(sim.scenario().scene.goal_list().size(), 4u);
  auto ctx = sim.make_context(3);
  CountingSink sink;
  double max_alpha = 0.0;
  const Counted c = count_tick_allocations(
      sim, ctx, sink, 1500, [&] { max_alpha = std::max(max_alpha, ctx.state().tick.alpha); });
  EXPECT_EQ(c.allocations, 0);
  EXPECT_GT(c.ticks, 500);  // the trial really ran
  EXPECT_EQ(sink.rows, ctx.tick());
  EXPECT_TRUE(ctx.state().estimation.inferred);
  EXPECT_GT(max_alpha, 0.0);  // assistance blended at some point
  EXPECT_GT(sink.filled, sink.rows * 40);
}

// The same tick as `telos run` writes it: the trace row formatted into CSV text and written to a
// file by the real CsvTraceWriter.
TEST(SimulationAllocation, ATickWritingItsRowToACsvFileAllocatesNothing) {
  const Simulation sim(load_scenario(
      telos::test::paper_scenario("task3-joystick.yaml"),
      {parse_override("assistance.estimator=rbii-2"), parse_override("operator.goal=jar_left")}));
  auto ctx = sim.make_context(5);
  const auto path = std::filesystem::path(::testing::TempDir()) / "allocation_trace.csv";
  Counted c;
  {
    CsvTraceWriter csv(path);
    c = count_tick_allocations(sim, ctx, csv, 300);
    csv.end();
  }
  EXPECT_EQ(c.allocations, 0);
  EXPECT_EQ(c.ticks, 300);
  std::ifstream in(path);
  const long lines = std::count(std::istreambuf_iterator<char>(in), {}, '\n');
  EXPECT_EQ(lines, 1 + 1 + c.ticks) << "a header, the first tick's row and one row per tick";
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace telos::scenarios
