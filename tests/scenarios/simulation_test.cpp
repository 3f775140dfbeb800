#include "telos/scenarios/simulation.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/source_tree.hpp"
#include "telos/core/memory_trace_sink.hpp"
#include "telos/core/same_bits.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/scenarios/device_log_recorder.hpp"
#include "telos/scenarios/measured_arm_plant.hpp"
#include "telos/scenarios/trial_summary.hpp"

namespace telos::scenarios {
namespace {

using telos::test::paper_scenario;

// A careful operator: high β_true, no tremor, no magnitude noise.
std::vector<Override> careful(std::vector<Override> more = {}) {
  std::vector<Override> o = {parse_override("operator.params.beta_true=20"),
                             parse_override("operator.params.tremor_sd=0"),
                             parse_override("operator.params.magnitude_noise_sd=0")};
  o.insert(o.end(), more.begin(), more.end());
  return o;
}

// Runs a trial of `sim` (seed `seed`) to tick `copy_at`, copies its context, and runs the trial
// and the copy on to tick `end`: the traces of the two continuations.
std::pair<MemoryTraceSink, MemoryTraceSink> rest_of_trial_and_of_its_copy(const Simulation& sim,
                                                                          std::uint64_t seed,
                                                                          std::int64_t copy_at,
                                                                          std::int64_t end) {
  auto ctx = sim.make_context(seed);
  (void)sim.kernel().run_until(ctx, copy_at);
  auto copy = ctx;
  std::pair<MemoryTraceSink, MemoryTraceSink> out;
  sim.kernel().begin_trace(out.first);
  sim.kernel().begin_trace(out.second);
  (void)sim.kernel().run_until(ctx, end, &out.first);
  (void)sim.kernel().run_until(copy, end, &out.second);
  return out;
}

TEST(Simulation, SameSeedGivesTheSameTraceAndSummaryBytes) {
  const Simulation sim(load_scenario(paper_scenario("task2-joystick.yaml"),
                                     {parse_override("trial.time_limit_s=5")}));
  MemoryTraceSink a;
  MemoryTraceSink b;
  const TrialResult ra = sim.run(5, &a);
  const TrialResult rb = sim.run(5, &b);
  ASSERT_EQ(a.rows().size(), 500u);  // 5 s at 100 Hz: no operator completes that early
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(summary_json(sim.scenario(), ra, "test"), summary_json(sim.scenario(), rb, "test"));
  MemoryTraceSink c;
  (void)sim.run(6, &c);
  EXPECT_NE(a.rows(), c.rows());
}

TEST(Simulation, EveryOperatorModelGivesTheSameBytesForTheSameSeedAndMoves) {
  for (const char* model : {"submovement", "correlated"}) {
    const Simulation sim(load_scenario(paper_scenario("task2-joystick.yaml"),
                                       {parse_override("trial.time_limit_s=4"),
                                        parse_override("operator.profile=calibrated-gamepad"),
                                        parse_override(std::string("operator.model=") + model)}));
    MemoryTraceSink a;
    MemoryTraceSink b;
    MemoryTraceSink c;
    (void)sim.run(5, &a);
    (void)sim.run(5, &b);
    (void)sim.run(6, &c);
    EXPECT_EQ(a.rows(), b.rows()) << model;
    EXPECT_NE(a.rows(), c.rows()) << model;
    const std::size_t vx = a.column("uh_vx");
    int moving = 0;
    for (const auto& row : a.rows()) moving += row[vx] != "0" ? 1 : 0;
    EXPECT_GT(moving, 50) << model;
  }
}

TEST(Simulation, ALogOperatorReplaysItsCommandsAsTheTrialsUserTwist) {
  const auto log = std::filesystem::path(::testing::TempDir()) / "replayed.csv";
  std::ofstream(log) << "t,x,y,z,vx,vy,vz,goal\n0,0,0,0,0.04,0,0,bottle_left\n"
                        "0.5,0,0,0,0,-0.03,0,bottle_left\n1.0,0,0,0,0,0,0,bottle_left\n";
  const Simulation sim(
      load_scenario(paper_scenario("task1-joystick.yaml"),
                    {parse_override("trial.time_limit_s=2"), parse_override("operator.model=log"),
                     parse_override("operator.log=" + log.string())}));
  MemoryTraceSink trace;
  (void)sim.run(1, &trace);
  const std::size_t vx = trace.column("uh_vx");
  const std::size_t vy = trace.column("uh_vy");
  EXPECT_EQ(std::stod(trace.rows()[10][vx]), 0.04);
  EXPECT_EQ(std::stod(trace.rows()[60][vy]), -0.03);
  EXPECT_EQ(std::stod(trace.rows()[150][vy]), 0.0);
  EXPECT_EQ(trace.rows()[10][trace.column("true_goal")], "bottle_left");
  // A log needs model: log, and model: log needs a log.
  EXPECT_THROW((void)load_scenario(paper_scenario("task1-joystick.yaml"),
                                   {parse_override("operator.log=" + log.string())}),
               InputError);
  EXPECT_THROW((void)load_scenario(paper_scenario("task1-joystick.yaml"),
                                   {parse_override("operator.model=log")}),
               InputError);
}

// A simulated trial recorded as a device log (DeviceLogRecorder) and replayed with
// operator.model: device-log: every trace column but the operator's status is the same, tick for
// tick; and a copy of the replay's context mid-trial replays the rest of it.
TEST(Simulation, ARecordedDeviceLogReplaysTheTrialAndACopiedContextItsRest) {
  const std::vector<Override> common = {parse_override("trial.time_limit_s=4"),
                                        parse_override("operator.intent.change_probability=1")};
  const Simulation original(load_scenario(paper_scenario("task2-sip-n-puff.yaml"), common));
  const auto log = std::filesystem::path(::testing::TempDir()) / "recorded_session.csv";
  MemoryTraceSink recorded;
  {
    std::ofstream out(log);
    DeviceLogRecorder recorder(original, out);
    TrialHooks hooks;
    hooks.trace = &recorded;
    hooks.after_tick = [&](const Context<SimState>& c) { recorder.record(c); };
    auto ctx = original.make_context(9);
    (void)original.run(ctx, 9, hooks);
  }
  std::vector<Override> replaying = common;
  replaying.push_back(parse_override("operator.model=device-log"));
  replaying.push_back(parse_override("operator.log=" + log.string()));
  const Simulation replay(load_scenario(paper_scenario("task2-sip-n-puff.yaml"), replaying));
  MemoryTraceSink replayed;
  (void)replay.run(9, &replayed);
  ASSERT_EQ(recorded.rows().size(), 400u);
  ASSERT_EQ(replayed.rows().size(), recorded.rows().size());
  const std::size_t status = recorded.column("operator");
  int moving_ticks = 0;
  for (std::size_t k = 0; k < recorded.rows().size(); ++k) {
    auto a = recorded.rows()[k];
    auto b = replayed.rows()[k];
    EXPECT_EQ(b[status], "moving") << k;
    a[status] = b[status];
    ASSERT_EQ(a, b) << "tick " << k;
    moving_ticks += a[recorded.column("uh_vx")] != "0" ? 1 : 0;
  }
  EXPECT_GT(moving_ticks, 20) << "the session moves the arm";
  const auto [rest, rest_of_copy] = rest_of_trial_and_of_its_copy(replay, 9, 150, 300);
  EXPECT_EQ(rest.rows(), rest_of_copy.rows());
  EXPECT_EQ(rest.rows().front(), replayed.rows()[150]);
}

TEST(Simulation, ACopiedContextReplaysTheRestOfTheTrial) {
  const Simulation sim(load_scenario(paper_scenario("task1-joystick.yaml"),
                                     {parse_override("trial.time_limit_s=6")}));
  const auto [a, b] = rest_of_trial_and_of_its_copy(sim, 11, 200, 400);
  EXPECT_EQ(a.rows(), b.rows());
}

TEST(Simulation, TraceHasTheDocumentedColumns) {
  const Simulation sim(load_scenario(paper_scenario("task1-joystick.yaml")));
  std::vector<std::string> names;
  for (const auto& c : sim.kernel().columns()) names.push_back(c.name);
  for (const char* expected :
       {"t", "q1", "q6", "ee_x", "ee_qw", "mode", "uh_vx", "uh_wz", "ub_vx", "alpha", "true_goal",
        "rbii-2.map", "rbii-2.confidence", "rbii-2.p.bottle_left", "amnesic.p.bottle_right",
        "memory.map", "rbii-1.confidence", "collision"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  for (const auto& c : sim.kernel().columns()) EXPECT_FALSE(c.description.empty()) << c.name;
}

TEST(Simulation, ACarefulOperatorReachesEachGoalOfTaskOne) {
  for (const char* goal : {"bottle_left", "bottle_right"}) {
    const Simulation sim(
        load_scenario(paper_scenario("task1-joystick.yaml"),
                      careful({parse_override(std::string("operator.goal=") + goal)})));
    const TrialResult r = sim.run(1);
    EXPECT_EQ(r.status, TrialStatus::goal_reached()) << goal;
    EXPECT_TRUE(r.task.completed) << goal;
    EXPECT_EQ(r.task.collisions, 0) << goal;
    EXPECT_GT(r.task.time_s, 1.0);
    EXPECT_GT(r.task.mode_switches, 0);  // at least translation → wrist/finger
    // Without a change of intent, rbii-2 ends the trial believing the right goal.
    EXPECT_GT(r.estimators[3].correct_confident_pct, 0.0) << goal;
  }
}

// The whole stack (OMPL reference, FCL world, resolved-rate control, both interfaces): a careful
// operator completes every goal of the 3-goal task without a collision, well within the limit.
TEST(Simulation, ACarefulOperatorCompletesEveryGoalOfTaskTwoWithBothInterfaces) {
  for (const char* file : {"task2-joystick.yaml", "task2-sip-n-puff.yaml"}) {
    for (const char* goal : {"cup_left", "cup_middle", "cup_right"}) {
      const Simulation sim(load_scenario(
          paper_scenario(file), careful({parse_override(std::string("operator.goal=") + goal),
                                         parse_override("operator.params.reaction_delay_s=0")})));
      const TrialResult r = sim.run(3);
      EXPECT_EQ(r.status, TrialStatus::goal_reached()) << file << " " << goal;
      EXPECT_EQ(r.task.collisions, 0) << file << " " << goal;
      EXPECT_LT(r.task.time_s, 60.0) << file << " " << goal;
    }
  }
}

// The paper's §6.3.3 finding, on the full simulation: over 10 seeds of a novice operator the
// Sip-N-Puff needs more time and more mode switches than the joystick.
TEST(Simulation, SipNPuffIsSlowerAndSwitchesMoreThanTheJoystick) {
  double time[2] = {0, 0};
  double switches[2] = {0, 0};
  const char* files[2] = {"task2-joystick.yaml", "task2-sip-n-puff.yaml"};
  for (int i = 0; i < 2; ++i) {
    const Simulation sim(load_scenario(paper_scenario(files[i])));
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const TrialResult r = sim.run(seed);
      time[i] += r.task.time_s;
      switches[i] += static_cast<double>(r.task.mode_switches);
    }
  }
  EXPECT_GT(time[1], time[0]);
  EXPECT_GT(switches[1], switches[0]);
}

TEST(Simulation, MetricListNamesEveryEstimatorAndTheTask) {
  const Simulation sim(load_scenario(paper_scenario("task1-joystick.yaml"),
                                     {parse_override("trial.time_limit_s=3")}));
  const auto metrics = sim.run(2).metric_list();
  const auto has = [&](const std::string& name) {
    return std::any_of(metrics.begin(), metrics.end(),
                       [&](const auto& m) { return m.first == name; });
  };
  EXPECT_TRUE(has("rbii-2.log_loss"));
  EXPECT_TRUE(has("memory.correct_confident_pct_at_50"));
  EXPECT_FALSE(has("amnesic.log_loss"));  // the paper computes none for it
  EXPECT_TRUE(has("task.time_s"));
  EXPECT_TRUE(has("task.mode_switches"));
}

TEST(SimulationLoop, AStopHookEndsTheTrialWithItsOwnStatusNotGoalReached) {
  const Simulation sim(load_scenario(paper_scenario("task1-joystick.yaml")));
  auto ctx = sim.make_context(4);
  TrialHooks hooks;
  std::int64_t before = 0;
  std::int64_t after = 0;
  hooks.before_tick = [&](const Context<SimState>& c) { EXPECT_EQ(c.tick(), before++); };
  hooks.after_tick = [&](const Context<SimState>& c) { EXPECT_EQ(c.tick(), ++after); };
  hooks.stop = [](const Context<SimState>& c) -> std::optional<TrialStatus> {
    if (c.tick() < 50) return std::nullopt;
    return TrialStatus::stopped("enough");
  };
  const TrialResult r = sim.run(ctx, 4, hooks);
  EXPECT_EQ(r.status, TrialStatus::stopped("enough"));
  EXPECT_FALSE(r.task.completed);
  EXPECT_EQ(r.task.ticks, 50);
  EXPECT_EQ(before, 50);
  EXPECT_EQ(after, 50);
}

TEST(SimulationLoop, TheEndTickGivesTimeLimitAndTheSameTraceAsStepping) {
  const Simulation sim(load_scenario(paper_scenario("task2-joystick.yaml")));
  MemoryTraceSink looped;
  auto ctx = sim.make_context(8);
  TrialHooks hooks;
  hooks.trace = &looped;
  hooks.end_tick = 120;
  const TrialResult r = sim.run(ctx, 8, hooks);
  EXPECT_EQ(r.status, TrialStatus::time_limit());
  EXPECT_EQ(r.task.ticks, 120);
  MemoryTraceSink stepped;
  auto by_hand = sim.make_context(8);
  sim.kernel().begin_trace(stepped);
  for (int i = 0; i < 120; ++i) ASSERT_TRUE(sim.kernel().step(by_hand, &stepped).running());
  EXPECT_EQ(looped.rows(), stepped.rows());
}

// Options whose plant is a measured arm reading `measurement` (which outlives the simulation).
SimulationOptions measured_plant(const ArmMeasurement& measurement) {
  SimulationOptions options;
  options.plant = [&measurement](const PlantParts& parts) {
    return std::make_unique<const MeasuredArmPlant>(measurement, parts.controller, parts.collision);
  };
  return options;
}

// The plant seam: a measured arm (as hardware in the loop has) stays where the measurement
// says, has the same collision columns, and everything between the two plant phases is the same
// code: the first tick, before anything moved, gives the same cells.
TEST(SimulationPlant, AMeasuredArmPlantLeavesTheArmToTheRobotAndKeepsTheRestOfTheTick) {
  const Scenario scenario = load_scenario(paper_scenario("task1-joystick.yaml"));
  const Simulation simulated(scenario);
  ArmMeasurement measurement;
  const Simulation measured(scenario, measured_plant(measurement));
  ASSERT_EQ(simulated.kernel().columns().size(), measured.kernel().columns().size());
  hardware::StatePacket start;
  for (int j = 0; j < 6; ++j) start.joint_angle[static_cast<std::size_t>(j)] = scenario.start[j];
  start.gripper = scenario.start_gripper;

  auto unmeasured = measured.make_context(2);
  EXPECT_EQ(measured.kernel().step(unmeasured).kind, KernelStatus::Kind::kFailed)
      << "a tick without a measurement fails";
  auto a = simulated.make_context(2);
  auto b = measured.make_context(2);
  MemoryTraceSink ta;
  MemoryTraceSink tc;
  simulated.kernel().begin_trace(ta);
  measured.kernel().begin_trace(tc);
  measurement.state = &start;
  for (int i = 0; i < 300; ++i) {
    ASSERT_TRUE(simulated.kernel().step(a, &ta).running());
    ASSERT_TRUE(measured.kernel().step(b, &tc).running());
  }
  EXPECT_EQ(ta.rows()[0], tc.rows()[0]);
  EXPECT_TRUE(b.state().plant.arm.q.isApprox(scenario.start));
  EXPECT_FALSE(a.state().plant.arm.q.isApprox(scenario.start));  // the simulated arm moved
  EXPECT_GT(b.state().plant.applied.qdot.norm(), 0.0);           // the command is there to send
}

// u_r(g) is kept while the end-effector pose keeps its bits: after every tick of a Sip-N-Puff trial
// (whose arm holds still through every mode switch) it is, bit for bit, the potential field at
// that tick's pose, and the arm did hold still for some ticks (the plant kept its frames then).
TEST(SimulationAutonomy, KeptTwistsAreTheFieldAtTheTicksPose) {
  const Scenario scenario = load_scenario(paper_scenario("task1-sip-n-puff.yaml"));
  const Simulation sim(scenario);
  const auto goals = scenario.scene.goal_list();
  models::PotentialFieldConfig field;
  field.v_max = scenario.assistance.max_linear.value_or(scenario.speeds.max_linear);
  field.w_max = scenario.speeds.max_angular;
  std::vector<Twist> fresh(goals.size());
  auto ctx = sim.make_context(4);
  int still = 0;
  for (int i = 0; i < 600; ++i) {
    const Joints before = ctx.state().plant.arm.q;
    ASSERT_TRUE(sim.kernel().step(ctx).running());
    const TickOutputs& tick = ctx.state().tick;
    models::potential_field_twists(tick.ee_pose, goals, {}, field, fresh);
    for (std::size_t g = 0; g < goals.size(); ++g) {
      ASSERT_TRUE(same_bits(fresh[g], tick.autonomy[g])) << "tick " << i << " goal " << g;
    }
    still += same_bits(before, ctx.state().plant.arm.q) ? 1 : 0;
  }
  EXPECT_GT(still, 50);
}

// The plant's link frames are a derived output computed once per configuration: after every
// tick they are, bit for bit, the forward kinematics of the arm the plant left, for the
// simulated arm (which moves) and for a measured one (which follows its measurement).
TEST(SimulationPlant, ThePlantsLinkFramesAreThoseOfItsArmAfterEveryTick) {
  const Scenario scenario = load_scenario(paper_scenario("task1-joystick.yaml"));
  const models::MicoKinematics kinematics;
  const auto frames_match = [&](const PlantState& plant) {
    const models::LinkFrames expected = kinematics.link_frames(plant.arm.q);
    for (std::size_t i = 0; i < expected.size(); ++i) {
      if (std::memcmp(expected[i].matrix().data(), plant.arm_frames[i].matrix().data(),
                      sizeof(double) * 16) != 0) {
        return false;
      }
    }
    return true;
  };
  const Simulation simulated(scenario);
  auto a = simulated.make_context(4);
  ASSERT_TRUE(frames_match(a.state().plant));
  for (int i = 0; i < 300; ++i) {
    ASSERT_TRUE(simulated.kernel().step(a).running());
    ASSERT_TRUE(frames_match(a.state().plant)) << "tick " << i;
  }
  EXPECT_FALSE(a.state().plant.arm.q.isApprox(scenario.start));  // the frames followed a motion

  ArmMeasurement measurement;
  const Simulation measured(scenario, measured_plant(measurement));
  auto b = measured.make_context(4);
  hardware::StatePacket packet;
  measurement.state = &packet;
  for (int i = 0; i < 50; ++i) {
    // The measured arm drifts away from the start, one joint after another.
    for (int j = 0; j < 6; ++j) {
      packet.joint_angle[static_cast<std::size_t>(j)] = scenario.start[j] + 0.002 * i * (j + 1);
    }
    packet.gripper = scenario.start_gripper;
    ASSERT_TRUE(measured.kernel().step(b).running());
    ASSERT_TRUE(frames_match(b.state().plant)) << "tick " << i;
    EXPECT_DOUBLE_EQ(b.state().plant.arm.q[5], scenario.start[5] + 0.012 * i);
  }
}

}  // namespace
}  // namespace telos::scenarios
