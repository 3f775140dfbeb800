// The trial side of a hardware-in-the-loop run, in process: the test plays the robot (it
// integrates the commanded joint velocities into the next measured state), so the collision
// guard and the move to the start are checked against the real kernel, collision world and
// planner without a network.
#include "telos/scenarios/hil_trial.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "telos/core/input_error.hpp"
#include "telos/hardware/recorded_input.hpp"
#include "telos/models/robot/joint_limits.hpp"
#include "telos/models/world/collision_world.hpp"

namespace telos::scenarios {
namespace {

// Task 1's table and bottles, a straight-line planner, and (when `wall_x` is given) a thin wall
// in front of the arm's home pose, across the way the joystick's forward axis (+x) moves it.
std::filesystem::path write_scenario(const std::string& name, const std::string& wall) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "hil_trial_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".yaml");
  std::ofstream(path) << "name: " << name << R"(
trial: {dt: 0.01, time_limit_s: 10, seed: 1}
world:
  table: {size: [1.2, 1.6, 0.05], position: [0.35, 0, -0.025]}
  objects:
    - {name: bottle_left, shape: cylinder, radius: 0.035, height: 0.2, position: [0.5977, -0.0523, 0.1]}
    - {name: bottle_right, shape: cylinder, radius: 0.035, height: 0.2, position: [0.4596, -0.3857, 0.1]}
)" << wall << R"(
goals:
  - {name: bottle_left, object: bottle_left, position: [0.5977, -0.0523, 0.09], orientation: [0.521337, 0.521337, 0.477711, 0.477711]}
  - {name: bottle_right, object: bottle_right, position: [0.4596, -0.3857, 0.09], orientation: [0.640866, 0.640866, 0.298816, 0.298816]}
robot: {start: home}
interface: {type: joystick}
operator: {goal: bottle_left}
assistance: {estimator: none}
planner: {name: straight-line}
)";
  return path;
}

hardware::StatePacket measured(const models::ArmState& arm, std::uint32_t sequence) {
  hardware::StatePacket p;
  p.sequence = sequence;
  for (int j = 0; j < 6; ++j) p.joint_angle[static_cast<std::size_t>(j)] = arm.q[j];
  p.gripper = arm.gripper;
  return p;
}

HilTrialOptions trial_options(std::int64_t ticks, bool move_to_start = true) {
  HilTrialOptions o;
  o.trial_ticks = ticks;
  o.move_to_start = move_to_start;
  return o;
}

Joints velocity_of(const hardware::HilCommand& c) {
  return Eigen::Map<const Joints>(c.velocity.data());
}

TEST(HilTrial, TheCollisionGuardCommandsZeroAndRecordsTheEvent) {
  const Scenario s = load_scenario(write_scenario(
      "wall",
      "    - {name: wall, shape: box, size: [0.02, 0.8, 0.8], position: [0.32, -0.2, 0.4]}"));
  // A recorded session, played through the same operator as a live device: the stick held
  // forward (translation mode: full speed along +x, into the wall) for the whole trial.
  models::DeviceLog log;
  log.source = "forward.csv";
  for (int k = 0; k <= 300; ++k) {
    models::DeviceLogRow row;
    row.t_s = k * s.trial.dt_s;
    row.signal.axes[0] = 1.0;
    log.rows.push_back(row);
  }
  hardware::RecordedInput forward(std::move(log), s.trial.dt_s);
  HilTrial trial(s, trial_options(300), 1, &forward);
  models::ArmState arm{s.start, 0.0};
  trial.prepare(measured(arm, 1));
  ASSERT_FALSE(trial.moved()) << "the arm starts at robot.start";
  const models::CollisionWorld world(models::CollisionModel::make(s.scene));
  int zero_commands_at_collision = 0;
  std::int64_t first_collision = -1;
  for (std::int64_t k = 0; k < 300; ++k) {
    hardware::HilTickInput in;
    in.tick = k;
    const hardware::StatePacket state = measured(arm, static_cast<std::uint32_t>(k + 1));
    in.state = &state;
    in.fresh = true;
    const hardware::HilCommand cmd = trial.step(in, nullptr);
    ASSERT_EQ(cmd.verdict, hardware::HilCommand::Verdict::kContinue) << cmd.message;
    const SimState& st = trial.context().state();
    if (st.plant.last_collision && st.plant.last_collision->tick == k) {
      if (first_collision < 0) first_collision = k;
      EXPECT_EQ(st.plant.last_collision->pair.name_b, "wall");
      if (velocity_of(cmd).isZero(0.0)) ++zero_commands_at_collision;
    } else if (first_collision < 0) {
      EXPECT_GT(velocity_of(cmd).norm(), 0.0) << "free motion is not held back, tick " << k;
    }
    // The robot: one tick of the command, as the fake arm applies it.
    arm.q = models::wrap_joints(arm.q + velocity_of(cmd) * s.trial.dt_s);
    models::CollisionWorld check = world;
    EXPECT_FALSE(check.collide(arm).in_collision) << "the arm reached the wall at tick " << k;
  }
  // 10 cm at 0.15 m/s is about 0.7 s: the wall is met well within the 3 s.
  ASSERT_GT(first_collision, 10);
  EXPECT_LT(first_collision, 200);
  EXPECT_EQ(trial.result().task.collisions, zero_commands_at_collision);
  EXPECT_GT(zero_commands_at_collision, 50) << "pushing on into the wall stays blocked";
}

TEST(HilTrial, AnArmAwayFromTheStartMovesThereSlowlyThenTheTrialBegins) {
  const Scenario s = load_scenario(write_scenario("move", ""));
  const MoveToStartOptions move;
  HilTrial trial(s, trial_options(50), 1);
  Joints away = s.start;
  away[0] += 0.4;  // j1, continuous
  away[2] += 0.3;  // j3, bounded
  models::ArmState arm{models::wrap_joints(away), 0.0};
  trial.prepare(measured(arm, 1));
  ASSERT_TRUE(trial.moved());
  EXPECT_GT(trial.move_duration_s(), 0.3 / (0.2 * models::JointLimits{}.max_speed[2]) - 0.05);
  const models::JointLimits limits;
  std::int64_t k = 0;
  for (; k < 5000 && !trial.in_trial(); ++k) {
    hardware::HilTickInput in;
    in.tick = k;
    const hardware::StatePacket state = measured(arm, static_cast<std::uint32_t>(k + 1));
    in.state = &state;
    const hardware::HilCommand cmd = trial.step(in, nullptr);
    ASSERT_EQ(cmd.verdict, hardware::HilCommand::Verdict::kContinue) << cmd.message;
    if (trial.in_trial()) break;  // this tick was the trial's first: the operator's command
    for (int j = 0; j < 6; ++j) {
      EXPECT_LE(std::abs(cmd.velocity[static_cast<std::size_t>(j)]),
                move.speed_fraction * limits.max_speed[j] + 1e-12)
          << "joint " << j << " at tick " << k;
    }
    arm.q = models::wrap_joints(arm.q + velocity_of(cmd) * s.trial.dt_s);
  }
  ASSERT_TRUE(trial.in_trial()) << "never arrived";
  EXPECT_EQ(trial.move_ticks(), k) << "the tick that arrived was the trial's first";
  EXPECT_EQ(trial.trial_ticks_run(), 1);
  EXPECT_LE(distance_to_start(s, trial.context().state().plant.arm.q), move.arrival_tolerance_rad);
}

TEST(HilTrial, NoMoveToStartRefusesAnArmAwayFromTheStart) {
  const Scenario s = load_scenario(write_scenario("refuse", ""));
  HilTrial trial(s, trial_options(50, false), 1);
  Joints away = s.start;
  away[1] += 0.2;
  try {
    trial.prepare(measured({away, 0.0}, 1));
    FAIL() << "accepted an arm 0.2 rad away";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.start: the arm is 0.200 rad from the start"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--no-move-to-start"), std::string::npos);
  }
  // Within the tolerance the trial begins where the arm is.
  Joints near = s.start;
  near[1] += 0.04;
  HilTrial close(s, trial_options(50, false), 1);
  EXPECT_NO_THROW(close.prepare(measured({near, 0.0}, 1)));
  EXPECT_FALSE(close.moved());
}

// How a run's end becomes the trial's status (docs/hardware.md's exit codes rest on it): a
// completed run keeps the kernel's status; a signal is "interrupted"; an exception is a
// failure unless the kernel failed first; the link, the driver or the pacer "failed: hil: …".
TEST(HilTrialStatus, TheRunsEndDecidesUnlessTheRunCompleted) {
  hardware::HilResult run;
  run.stop = hardware::HilStop::kCompleted;
  EXPECT_EQ(hil_trial_status(run, TrialStatus::goal_reached()), TrialStatus::goal_reached());
  EXPECT_EQ(hil_trial_status(run, TrialStatus::time_limit()), TrialStatus::time_limit());
  run.stop = hardware::HilStop::kInterrupted;
  EXPECT_EQ(hil_trial_status(run, TrialStatus::goal_reached()), TrialStatus::interrupted());
  run.stop = hardware::HilStop::kControllerFailed;
  run.message = "the arm did not reach robot.start within 6 s";
  EXPECT_EQ(hil_trial_status(run, TrialStatus::time_limit()),
            TrialStatus::failed("the arm did not reach robot.start within 6 s"));
  EXPECT_EQ(hil_trial_status(run, TrialStatus::failed("operator: no reference")),
            TrialStatus::failed("operator: no reference"));
  run.stop = hardware::HilStop::kMissingState;
  run.message.clear();
  const TrialStatus lost = hil_trial_status(run, TrialStatus::time_limit());
  EXPECT_EQ(lost.kind, TrialStatus::Kind::kFailed);
  EXPECT_EQ(to_string(lost), "failed: hil: " + run.status_text());
  EXPECT_TRUE(to_string(lost).starts_with("failed: hil: missing-state")) << to_string(lost);
}

}  // namespace
}  // namespace telos::scenarios
