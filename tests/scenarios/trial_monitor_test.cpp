#include "telos/scenarios/trial_monitor.hpp"

#include <gtest/gtest.h>

#include "support/source_tree.hpp"
#include "telos/scenarios/simulation.hpp"

namespace telos::scenarios {
namespace {

// A trial's context (tick 0), for the monitor to look at; no tick is stepped.
const Simulation& simulation() {
  static const Simulation sim(load_scenario(telos::test::paper_scenario("task1-joystick.yaml"),
                                            {parse_override("planner.name=straight-line")}));
  return sim;
}

KernelStatus kernel_status(KernelStatus::Kind kind, std::string message, std::int64_t tick) {
  return {kind, std::move(message), tick};
}

// The table of trial_monitor.hpp, row by row.
TEST(TrialMonitor, AComponentsTerminationIsGoalReachedOnlyWhenTheTaskWasCompletedAtThatTick) {
  SimState state = simulation().make_context(1).state();
  using K = KernelStatus::Kind;
  // Nothing completed: a component that ends the run stops it, it does not reach the goal.
  EXPECT_EQ(TrialMonitor::status_of(state, kernel_status(K::kReachedTermination, "guard: why", 7)),
            TrialStatus::stopped("guard: why"));
  state.task.completed_tick = 7;
  EXPECT_EQ(TrialMonitor::status_of(state, kernel_status(K::kReachedTermination, "task: done", 7)),
            TrialStatus::goal_reached());
  // Completed at an earlier tick: this tick's termination is another component's.
  EXPECT_EQ(TrialMonitor::status_of(state, kernel_status(K::kReachedTermination, "guard: why", 8)),
            TrialStatus::stopped("guard: why"));
  EXPECT_EQ(TrialMonitor::status_of(state, kernel_status(K::kFailed, "operator: no path", 7)),
            TrialStatus::failed("operator: no path"));
  EXPECT_EQ(TrialMonitor::status_of(state, kernel_status(K::kStopped, "stop condition", 7)),
            TrialStatus::stopped("stop condition"));
  EXPECT_EQ(TrialMonitor::status_of(state, kernel_status(K::kRunning, "", 7)),
            TrialStatus::time_limit());
}

TEST(TrialMonitor, ARunningTickGoesOnUntilTheEndTickOrTheStopHook) {
  const auto ctx = simulation().make_context(1);  // at tick 0
  const KernelStatus running = kernel_status(KernelStatus::Kind::kRunning, "", 0);
  TrialMonitor open_ended(1);
  EXPECT_EQ(open_ended(ctx, running), MonitorDecision::kContinue);
  EXPECT_EQ(open_ended.status(), TrialStatus::time_limit());  // until it ends otherwise
  TrialMonitor at_limit(0);
  EXPECT_EQ(at_limit(ctx, running), MonitorDecision::kStop);
  EXPECT_EQ(at_limit.status(), TrialStatus::time_limit());
  // The stop hook is asked before the limit, and its status is the trial's.
  TrialMonitor hooked(0, [](const Context<SimState>&) -> std::optional<TrialStatus> {
    return TrialStatus::failed("hil: link lost");
  });
  EXPECT_EQ(hooked(ctx, running), MonitorDecision::kStop);
  EXPECT_EQ(hooked.status(), TrialStatus::failed("hil: link lost"));
  // A finished tick ends the trial whatever the hook would say.
  TrialMonitor failed(10, [](const Context<SimState>&) -> std::optional<TrialStatus> {
    return TrialStatus::interrupted();
  });
  EXPECT_EQ(failed(ctx, kernel_status(KernelStatus::Kind::kFailed, "controller: nan", 0)),
            MonitorDecision::kStop);
  EXPECT_EQ(failed.status(), TrialStatus::failed("controller: nan"));
}

}  // namespace
}  // namespace telos::scenarios
