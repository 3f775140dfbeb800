#include "telos/scenarios/device_log_recorder.hpp"

#include "telos/core/check.hpp"
#include "telos/models/operator/device_log.hpp"
#include "telos/scenarios/simulation.hpp"

namespace telos::scenarios {

DeviceLogRecorder::DeviceLogRecorder(const Simulation& simulation, std::ostream& out) : out_(&out) {
  for (const auto& g : simulation.scenario().scene.goal_list()) goal_names_.push_back(g.name);
  models::write_device_log_header(*out_, true);
}

void DeviceLogRecorder::record(const Context<SimState>& ctx) {
  TELOS_CHECK(ctx.tick() > 0, "a device log row is recorded after its tick");
  const TeleopSlice& teleop = ctx.state().teleop;
  button_ = models::write_device_log_tick(*out_, ctx.clock().time(ctx.tick() - 1), teleop.signal,
                                          button_, goal_names_[teleop.true_goal]);
}

}  // namespace telos::scenarios
