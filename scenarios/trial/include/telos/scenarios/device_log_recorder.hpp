#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "telos/core/context.hpp"
#include "telos/scenarios/sim_state.hpp"

namespace telos::scenarios {

class Simulation;

/// Writes a trial's raw device session as a device log (`models::DeviceLog`, docs/hardware.md,
/// "Recorded device logs"): one row per tick, at the tick's time, with the signal the operator
/// gave its control interface and the true goal's name — what `operator.model: device-log`
/// replays. Used as `TrialHooks::after_tick` (`record`), so the log and the trace are of the same
/// ticks. A tick whose signal counts several presses (a replayed log's, a real device's) gets
/// extra rows within the replay's time tolerance (`models::write_device_log_tick`), so each press
/// is replayed. Replaying the log of a trial gives the trial's interface modes, user commands,
/// true goals and (the operator's outputs being the same) trajectory tick for tick.
class DeviceLogRecorder {
 public:
  /// Writes the header to `out` now. `simulation` and `out` outlive the recorder.
  DeviceLogRecorder(const Simulation& simulation, std::ostream& out);

  /// Writes the row of the tick `ctx` has just run (`ctx.tick() − 1`). @pre called once per tick,
  /// after the tick.
  void record(const Context<SimState>& ctx);

 private:
  std::ostream* out_;
  std::vector<std::string> goal_names_;
  bool button_ = false;  // the mode button of the last row written
};

}  // namespace telos::scenarios
