#include "telos/scenarios/trial_monitor.hpp"

namespace telos::scenarios {

TrialStatus TrialMonitor::status_of(const SimState& state, const KernelStatus& status) {
  switch (status.kind) {
    case KernelStatus::Kind::kFailed:
      return TrialStatus::failed(status.message);
    case KernelStatus::Kind::kReachedTermination:
      if (state.task.completed_tick == status.tick) return TrialStatus::goal_reached();
      return TrialStatus::stopped(status.message);
    case KernelStatus::Kind::kStopped:
      return TrialStatus::stopped(status.message);
    case KernelStatus::Kind::kRunning:
      break;
  }
  return TrialStatus::time_limit();
}

MonitorDecision TrialMonitor::operator()(const Context<SimState>& ctx, const KernelStatus& status) {
  if (!status.running()) {
    status_ = status_of(ctx.state(), status);
    return MonitorDecision::kStop;
  }
  if (stop_) {
    if (auto stopped = stop_(ctx)) {
      status_ = std::move(*stopped);
      return MonitorDecision::kStop;
    }
  }
  if (ctx.tick() >= end_tick_) {
    status_ = TrialStatus::time_limit();
    return MonitorDecision::kStop;
  }
  return MonitorDecision::kContinue;
}

}  // namespace telos::scenarios
