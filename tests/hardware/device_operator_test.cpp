// A person at an input device as an operator: `DeviceOperator` passes each poll's raw signal on
// unchanged, takes y_t from its schedule operator, draws nothing, and reads neutral once the
// device failed — played here through a recorded device log, the device a replayed session uses.
#include "telos/hardware/device_operator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "telos/core/clock.hpp"
#include "telos/hardware/recorded_input.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"

namespace telos::hardware {
namespace {

constexpr double kDt = 0.01;

// The schedule of the trial: goal 0 from tick 0, goal 1 from tick 2 (0.02 s).
class ScheduleOperator final : public models::Operator {
 public:
  models::OperatorState initial_state(RandomStream&) const override {
    models::OperatorState s;
    const std::array<models::ScriptedIntent, 2> intents{{{0, 0.0}, {1, 2 * kDt}}};
    s.schedule = models::IntentSchedule::scripted(intents, 2, Clock(kDt), "test");
    return s;
  }
  models::OperatorOutput step(const models::OperatorInput&, const models::ControlInterface&,
                              const models::InterfaceState&, const models::ReferenceProvider&,
                              models::OperatorState*, RandomStream&) const override {
    ADD_FAILURE() << "a device operator never steps its schedule operator";
    return {};
  }
};

models::DeviceLogRow row(double t_s, double x, double y, double twist, bool button,
                         double pressure) {
  models::DeviceLogRow r;
  r.t_s = t_s;
  r.signal.axes = {x, y, twist};
  r.signal.button = button;
  r.signal.pressure = pressure;
  return r;
}

TEST(DeviceSignal, IsTheSampleWithAPressSinceTheLastPollAsTheButton) {
  InputSample s;
  s.x = 0.5;
  s.y = -0.25;
  s.twist = 1.0;
  s.pressure = 0.3;
  s.mode_presses = 1;  // pressed and released between two polls
  const models::DeviceSignal d = device_signal(s);
  EXPECT_EQ(d.axes[0], 0.5);
  EXPECT_EQ(d.axes[1], -0.25);
  EXPECT_EQ(d.axes[2], 1.0);
  EXPECT_EQ(d.pressure, 0.3);
  EXPECT_TRUE(d.button);
  EXPECT_EQ(d.presses, 1);
  s.mode_presses = 2;  // two presses between two polls: two mode switches at the interface
  EXPECT_EQ(device_signal(s).presses, 2);
  s.mode_presses = 0;
  EXPECT_FALSE(device_signal(s).button);
  s.mode_button = true;  // held
  EXPECT_TRUE(device_signal(s).button);
}

TEST(DeviceOperator, ReplaysTheDeviceWithTheScheduledGoalAndDrawsNothing) {
  RecordedInput log({{row(0.0, 0.0, 0.0, 0.0, false, 0.0), row(kDt, 1.0, 0.0, 0.0, false, 0.0),
                      row(2 * kDt, 0.0, -0.5, 0.25, true, 0.0)},
                     false,
                     "session.csv"},
                    kDt);
  const DeviceOperator op(log, std::make_unique<ScheduleOperator>());
  const models::JoystickInterface interface(models::JoystickOptions{});
  const models::StraightLineProvider references;
  RandomStream rng = RandomStream::derive(7, "operator", 0);
  const RandomStream untouched = rng;
  models::OperatorState state = op.initial_state(rng);
  const models::InterfaceState display = interface.initial_state();
  struct Expected {
    double x, y, twist;
    bool button;
    std::size_t goal;
  };
  // The last row holds for one tick after its time (the button held: still "pressed"), then
  // the log has played out.
  const std::vector<Expected> expected{{0, 0, 0, false, 0},      {1, 0, 0, false, 0},
                                       {0, -0.5, 0.25, true, 1}, {0, -0.5, 0.25, true, 1},
                                       {0, 0, 0, false, 1}};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    models::OperatorInput input;
    input.tick = static_cast<std::int64_t>(k);
    const models::OperatorOutput out =
        op.step(input, interface, display, references, &state, rng);
    EXPECT_EQ(out.signal.axes[0], expected[k].x) << "tick " << k;
    EXPECT_EQ(out.signal.axes[1], expected[k].y) << "tick " << k;
    EXPECT_EQ(out.signal.axes[2], expected[k].twist) << "tick " << k;
    EXPECT_EQ(out.signal.button, expected[k].button) << "tick " << k;
    EXPECT_EQ(out.intended_goal, expected[k].goal) << "tick " << k;
    EXPECT_EQ(out.status, models::OperatorStatus::kMoving);
    EXPECT_EQ(state.last_tick, input.tick);
  }
  // The device failed: the last signal is neutral (asserted above) and the fault stays.
  EXPECT_EQ(op.device().fault(), InputFault::kEndOfFile);
  EXPECT_EQ(rng.next_u64(), RandomStream(untouched).next_u64()) << "the operator drew nothing";
}

}  // namespace
}  // namespace telos::hardware
