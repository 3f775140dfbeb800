// A whole simulation tick allocates no heap memory: this binary counts every global operator new.
#include <gtest/gtest.h>

#include <algorithm>
#include <variant>

#include "support/counting_new.hpp"
#include "support/source_tree.hpp"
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
  sim.kernel().begin_trace(sink);
  // Warm-up: tick 0 plans the operator's reference (the one allocation a trial makes while it
  // runs, when the operator's goal changes; this scenario has no change of intent).
  ASSERT_TRUE(sim.kernel().step(ctx, &sink).running());
  // Every tick that goes on is counted; the last one, which ends the trial, may compose its
  // status message.
  double max_alpha = 0.0;
  long allocations = 0;
  long counted = 0;
  for (int i = 0; i < 1500; ++i) {
    const long before = telos::test::allocation_count();
    const KernelStatus status = sim.kernel().step(ctx, &sink);
    const long after = telos::test::allocation_count();
    if (!status.running()) break;
    allocations += after - before;
    ++counted;
    max_alpha = std::max(max_alpha, ctx.state().tick.alpha);
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(counted, 500);  // the trial really ran
  EXPECT_EQ(sink.rows, ctx.tick());
  EXPECT_TRUE(ctx.state().estimation.inferred);
  EXPECT_GT(max_alpha, 0.0);  // assistance blended at some point
  EXPECT_GT(sink.filled, sink.rows * 40);
}

}  // namespace
}  // namespace telos::scenarios
