#include "telos/scenarios/shared_references.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/source_tree.hpp"
#include "telos/core/memory_trace_sink.hpp"

namespace telos::scenarios {
namespace {

using telos::test::paper_scenario;

Scenario task1(std::vector<std::string> sets) {
  std::vector<Override> overrides = {parse_override("trial.time_limit_s=3")};
  for (const auto& s : sets) overrides.push_back(parse_override(s));
  return load_scenario(paper_scenario("task1-joystick.yaml"), overrides);
}

TEST(ReferenceKey, OnlyWhatReferencesArePlannedFromChangesIt) {
  const std::string base = reference_key(task1({}));
  // Operator, inference, interface and trial-length values plan nothing.
  for (const char* same : {"inference.beta=3", "inference.delta=0.2", "interface.max_linear=0.1",
                           "operator.params.beta_true=20", "trial.time_limit_s=9"}) {
    EXPECT_EQ(reference_key(task1({same})), base) << same;
  }
  // The scene, the start, the planner and the tick are what a plan is made from.
  for (const char* other :
       {"planner.seed=2", "planner.max_iterations=100", "planner.approach_offset_m=0.2",
        "planner.name=straight-line", "trial.dt=0.02", "robot.gripper=0.5",
        "goals[0].position=[0.58, -0.05, 0.09]"}) {
    EXPECT_NE(reference_key(task1({other})), base) << other;
  }
}

TEST(SharedReferences, ASimulationOfTheSameKeyReusesTheReferencesAndRunsTheSameTrial) {
  SharedReferences shared;
  const auto first = shared.simulation(task1({}));
  const auto again = shared.simulation(task1({"operator.params.beta_true=20"}));
  const auto other = shared.simulation(task1({"planner.seed=2"}));
  EXPECT_EQ(again->references(), first->references());
  EXPECT_NE(other->references(), first->references());
  // The shared references give the trial a provider of its own would: the same bytes.
  const Simulation alone(task1({"operator.params.beta_true=20"}));
  MemoryTraceSink shared_trace;
  MemoryTraceSink own_trace;
  const TrialResult a = again->run(4, &shared_trace);
  const TrialResult b = alone.run(4, &own_trace);
  ASSERT_EQ(shared_trace.rows().size(), 300u);  // 3 s at 100 Hz
  EXPECT_EQ(shared_trace.rows(), own_trace.rows());
  EXPECT_EQ(a.metric_list(), b.metric_list());
}

}  // namespace
}  // namespace telos::scenarios
