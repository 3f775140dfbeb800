#include "telos/core/kernel.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <memory>
#include <tuple>
#include <type_traits>
#include <utility>

#include "core/toy_system.hpp"
#include "telos/core/memory_trace_sink.hpp"

namespace telos {
namespace {

using testing::make_walks;
using testing::RandomWalk;
using testing::ToyState;

// Components run exactly on their (period, offset) schedule and in phase order (then in the
// order they were added), for random sets of components.
RC_GTEST_PROP(KernelSchedule, RunsOnRateAndInPhaseOrder, ()) {
  const int n = *rc::gen::inRange(1, 16);
  struct Spec {
    Phase phase;
    Rate rate;
  };
  std::vector<Spec> specs;
  Kernel<ToyState> kernel;
  for (int i = 0; i < n; ++i) {
    const auto phase = static_cast<Phase>(*rc::gen::inRange(0, kPhaseCount));
    const auto period = *rc::gen::inRange<std::int64_t>(1, 12);
    const auto offset = *rc::gen::inRange<std::int64_t>(0, period);
    specs.push_back({phase, Rate::every(period, offset)});
    kernel.add(std::make_unique<RandomWalk>(i, phase, specs.back().rate));
  }
  ToyState initial;
  initial.keep_log = true;
  auto ctx = kernel.make_context(initial);
  const std::int64_t ticks = *rc::gen::inRange<std::int64_t>(1, 60);
  const auto status = kernel.run_until(ctx, ticks);
  RC_ASSERT(status.running());
  RC_ASSERT(ctx.tick() == ticks);

  // The expected log: for each tick, components sorted stably by phase, filtered by rate.
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return specs[static_cast<std::size_t>(a)].phase < specs[static_cast<std::size_t>(b)].phase;
  });
  std::vector<std::int64_t> expected;
  for (std::int64_t t = 0; t < ticks; ++t) {
    for (const int id : order) {
      const Rate r = specs[static_cast<std::size_t>(id)].rate;
      if (t % r.period() == r.offset()) expected.push_back(t * 64 + id);
    }
  }
  RC_ASSERT(ctx.state().log == expected);
}

std::vector<std::vector<std::string>> run_trace(const Kernel<ToyState>& kernel,
                                                Context<ToyState> ctx, std::int64_t ticks) {
  MemoryTraceSink sink;
  kernel.begin_trace(sink);
  kernel.run_until(ctx, ctx.tick() + ticks, &sink);
  return sink.rows();
}

// Outside `Kernel::make_context` and the components' `update`, the state can only be read: a
// context offers no accessor through which a loop, a monitor or a CLI could write it.
template <class C>
concept WritableFromOutside = requires(C& c) {
  c.mutable_state();
};
template <class C>
concept StateReadsMutable =
    !std::is_const_v<std::remove_reference_t<decltype(std::declval<C&>().state())>>;

TEST(KernelContext, TheStateIsReadOnlyOutsideTheStep) {
  EXPECT_FALSE(WritableFromOutside<Context<ToyState>>);
  EXPECT_FALSE(StateReadsMutable<Context<ToyState>>);
  // The one way in: the initial state handed to make_context.
  const auto kernel = make_walks(2);
  ToyState initial;
  initial.keep_log = true;
  const auto ctx = kernel.make_context(initial);
  EXPECT_TRUE(ctx.state().keep_log);
}

TEST(KernelDeterminism, TwoContextsFromOneSeedGiveIdenticalTraces) {
  const auto kernel = make_walks(5);
  const auto a = run_trace(kernel, kernel.make_context({}, {42, 0}), 500);
  const auto b = run_trace(kernel, kernel.make_context({}, {42, 0}), 500);
  ASSERT_EQ(a.size(), 500u);
  EXPECT_EQ(a, b);
}

TEST(KernelDeterminism, CopyingAContextMidRunReplaysTheRest) {
  const auto kernel = make_walks(5);
  auto ctx = kernel.make_context({}, {7, 3});
  kernel.run_until(ctx, 250);
  const Context<ToyState> snapshot = ctx;  // a copy is a snapshot
  const auto continued = run_trace(kernel, ctx, 250);
  const auto replayed = run_trace(kernel, snapshot, 250);
  ASSERT_EQ(continued.size(), 250u);
  EXPECT_EQ(continued, replayed);
  EXPECT_EQ(continued.front()[0], "2.5");  // t of tick 250 at dt 0.01
}

TEST(KernelDeterminism, DifferentRootSeedOrTrialGivesADifferentTrace) {
  const auto kernel = make_walks(3);
  const auto a = run_trace(kernel, kernel.make_context({}, {42, 0}), 100);
  const auto b = run_trace(kernel, kernel.make_context({}, {43, 0}), 100);
  const auto c = run_trace(kernel, kernel.make_context({}, {42, 1}), 100);
  EXPECT_NE(a, b);
  EXPECT_NE(a, c);
}

class Stopper final : public Component<ToyState> {
 public:
  Stopper(std::int64_t at, bool fail)
      : Component<ToyState>("stopper", Phase::kRecord), at_(at), fail_(fail) {}
  UpdateStatus update(const Context<ToyState>& ctx, ToyState&, RandomStream&) const override {
    if (ctx.tick() != at_) return UpdateStatus::ok();
    return fail_ ? UpdateStatus::fail("broke") : UpdateStatus::terminate("done");
  }

 private:
  std::int64_t at_;
  bool fail_;
};

TEST(KernelStatus, TerminationCompletesTheTickAndFailureDoesNot) {
  auto kernel = make_walks(1);
  kernel.add(std::make_unique<Stopper>(9, false));
  auto ctx = kernel.make_context({});
  auto status = kernel.run_until(ctx, 100);
  EXPECT_EQ(status.kind, KernelStatus::Kind::kReachedTermination);
  EXPECT_EQ(status.tick, 9);
  EXPECT_EQ(status.message, "stopper: done");
  EXPECT_EQ(ctx.tick(), 10);

  Kernel<ToyState> failing = make_walks(1);
  failing.add(std::make_unique<Stopper>(4, true));
  auto fctx = failing.make_context({});
  status = failing.run_until(fctx, 100);
  EXPECT_EQ(status.kind, KernelStatus::Kind::kFailed);
  EXPECT_EQ(status.message, "stopper: broke");
  EXPECT_EQ(fctx.tick(), 4);
}

TEST(KernelStatus, PredicateStopsTheRun) {
  const auto kernel = make_walks(1);
  auto ctx = kernel.make_context({});
  const auto status = kernel.run_until(ctx, 1000, nullptr,
                                       [](const Context<ToyState>& c) { return c.tick() == 30; });
  // A predicate is not a component asking to end the run: the status says so.
  EXPECT_EQ(status.kind, KernelStatus::Kind::kStopped);
  EXPECT_EQ(status.message, "stop condition");
  EXPECT_EQ(ctx.tick(), 30);
}

TEST(KernelRun, TheMonitorAloneEndsTheLoopAndBeforeTickRunsBeforeEveryTick) {
  auto kernel = make_walks(1);
  kernel.add(std::make_unique<Stopper>(40, false));
  auto ctx = kernel.make_context({});
  std::vector<std::int64_t> before;
  std::vector<KernelStatus::Kind> seen;
  RunHooks<ToyState> hooks;
  hooks.before_tick = [&](const Context<ToyState>& c) {
    before.push_back(c.tick());
    return MonitorDecision::kContinue;
  };
  // This monitor ignores the stopper's request and ends the run two ticks after it.
  hooks.monitor = [&](const Context<ToyState>& c, const KernelStatus& s) {
    seen.push_back(s.kind);
    return c.tick() == 42 ? MonitorDecision::kStop : MonitorDecision::kContinue;
  };
  const KernelStatus last = kernel.run(ctx, hooks);
  EXPECT_EQ(ctx.tick(), 42);
  EXPECT_EQ(last.tick, 41);
  EXPECT_EQ(last.kind, KernelStatus::Kind::kRunning);
  ASSERT_EQ(before.size(), 42u);
  for (std::size_t i = 0; i < before.size(); ++i)
    EXPECT_EQ(before[i], static_cast<std::int64_t>(i));
  ASSERT_EQ(seen.size(), 42u);
  EXPECT_EQ(seen[40], KernelStatus::Kind::kReachedTermination);
  EXPECT_EQ(seen[39], KernelStatus::Kind::kRunning);
}

TEST(KernelRun, BeforeTickCanEndTheRunBeforeATickBegins) {
  const auto kernel = make_walks(1);
  auto ctx = kernel.make_context({});
  int monitored = 0;
  RunHooks<ToyState> hooks;
  // A pacer that says no at tick 7: tick 7 never runs, and the monitor never sees it.
  hooks.before_tick = [](const Context<ToyState>& c) {
    return c.tick() == 7 ? MonitorDecision::kStop : MonitorDecision::kContinue;
  };
  hooks.monitor = [&](const Context<ToyState>&, const KernelStatus&) {
    ++monitored;
    return MonitorDecision::kContinue;
  };
  const KernelStatus last = kernel.run(ctx, hooks);
  EXPECT_EQ(ctx.tick(), 7);
  EXPECT_EQ(monitored, 7);
  EXPECT_EQ(last.tick, 6) << "the status of the last tick that ran";
  EXPECT_EQ(last.kind, KernelStatus::Kind::kRunning);

  // Stopped before the first tick: nothing ran, and the run says so.
  auto idle = kernel.make_context({});
  hooks.before_tick = [](const Context<ToyState>&) { return MonitorDecision::kStop; };
  const KernelStatus none = kernel.run(idle, hooks);
  EXPECT_EQ(idle.tick(), 0);
  EXPECT_EQ(none.kind, KernelStatus::Kind::kStopped);
}

TEST(KernelRun, RunUntilAndRunGiveTheSameTrace) {
  const auto kernel = make_walks(3);
  auto a = kernel.make_context({}, {5, 0});
  auto b = kernel.make_context({}, {5, 0});
  MemoryTraceSink sa;
  MemoryTraceSink sb;
  kernel.begin_trace(sa);
  kernel.begin_trace(sb);
  (void)kernel.run_until(a, 50, &sa);
  RunHooks<ToyState> hooks;
  hooks.sink = &sb;
  hooks.monitor = [](const Context<ToyState>& c, const KernelStatus&) {
    return c.tick() < 50 ? MonitorDecision::kContinue : MonitorDecision::kStop;
  };
  (void)kernel.run(b, hooks);
  EXPECT_EQ(sa.rows().size(), 50u);
  EXPECT_EQ(sa.rows(), sb.rows());
}

// A component that writes `cells` cells into its one declared column.
class Miswriter final : public Component<ToyState> {
 public:
  explicit Miswriter(std::size_t cells)
      : Component<ToyState>("miswriter", Phase::kRecord), cells_(cells) {}
  UpdateStatus update(const Context<ToyState>&, ToyState&, RandomStream&) const override {
    return UpdateStatus::ok();
  }
  void declare_columns(std::vector<TraceColumn>* columns) const override {
    columns->push_back({"only", "", "the one declared column"});
  }
  void record(const Context<ToyState>&, TraceRow& row) const override {
    EXPECT_EQ(row.next_column().name, "only");
    for (std::size_t i = 0; i < cells_; ++i) row.add(1.0);
  }

 private:
  std::size_t cells_;
};

TEST(KernelTraceDeathTest, ARowWithMoreOrFewerCellsThanDeclaredColumnsAborts) {
  for (const std::size_t cells : {std::size_t{0}, std::size_t{2}}) {
    Kernel<ToyState> kernel;
    kernel.add(std::make_unique<Miswriter>(cells));
    auto ctx = kernel.make_context({});
    MemoryTraceSink sink;
    kernel.begin_trace(sink);
    EXPECT_DEATH((void)kernel.step(ctx, &sink), "cells") << cells;
  }
  Kernel<ToyState> right;
  right.add(std::make_unique<Miswriter>(1));
  auto ctx = right.make_context({});
  MemoryTraceSink sink;
  right.begin_trace(sink);
  (void)right.step(ctx, &sink);
  ASSERT_EQ(sink.rows().size(), 1u);
  EXPECT_EQ(sink.rows()[0][1], "1");
}

TEST(KernelTrace, ColumnsAreTimeThenEachComponentsInRunOrder) {
  Kernel<ToyState> kernel;
  kernel.add(std::make_unique<RandomWalk>(1, Phase::kEstimation, Rate()));
  kernel.add(std::make_unique<RandomWalk>(0, Phase::kPlant, Rate()));
  ASSERT_EQ(kernel.columns().size(), 3u);
  EXPECT_EQ(kernel.columns()[0].name, "t");
  EXPECT_EQ(kernel.columns()[1].name, "walk0");
  EXPECT_EQ(kernel.columns()[2].name, "walk1");
}

}  // namespace
}  // namespace telos
