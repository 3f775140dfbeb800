// An operator + interface tick allocates nothing once the reference is planned: this binary
// counts every global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "models/operator/kinematic_harness.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"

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

namespace telos::models {
namespace {

long allocations_over_ticks(const ControlInterface& interface) {
  SimulatedOperatorConfig config;
  config.params = OperatorParams::end_user();  // every noise source on
  config.goals = testing::scene_goals();
  IntentDrawOptions intent;
  intent.initial_goal = 1;
  config.intent = intent;
  const SimulatedOperator op(config);
  const StraightLineProvider lines;
  RandomStream rng(17);
  TeleopState state = make_teleop_state(op, interface, rng);
  testing::KinematicArm arm{testing::scene_start(), 0.0};
  OperatorInput in;
  auto step = [&](std::int64_t t) {
    in.tick = t;
    in.ee_pose = arm.pose;
    in.gripper_closure = arm.gripper_closure;
    const auto out = teleop_step(op, interface, lines, in, &state, rng);
    arm.integrate(out.interface, 0.01);
  };
  step(0);  // plans the reference: allowed to allocate
  const long before = g_allocations.load();
  for (std::int64_t t = 1; t < 2000; ++t) step(t);
  return g_allocations.load() - before;
}

TEST(OperatorAllocation, JoystickTicksAllocateNothing) {
  EXPECT_EQ(allocations_over_ticks(JoystickInterface()), 0);
}

TEST(OperatorAllocation, SipNPuffTicksAllocateNothing) {
  EXPECT_EQ(allocations_over_ticks(SipNPuffInterface()), 0);
}

TEST(OperatorAllocation, TheCounterSeesAReplan) {
  const StraightLineProvider lines;
  const long before = g_allocations.load();
  const auto r = lines.plan({});
  EXPECT_GT(g_allocations.load() - before, 0);
  EXPECT_NE(r.reference, nullptr);
}

}  // namespace
}  // namespace telos::models
