#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "telos/core/random_stream.hpp"
#include "telos/core/rate.hpp"
#include "telos/core/trace_sink.hpp"

namespace telos {

template <class State>
class Context;

/// The fixed phases of a tick, in the order the kernel runs them (see kernel.hpp).
enum class Phase : std::uint8_t {
  kPlant,        ///< read the plant: arm joints from the integrator or the hardware link
  kPerception,   ///< forward kinematics, collision and distance queries
  kOperator,     ///< the operator (simulated, replayed or real) and its control interface
  kAutonomy,     ///< the autonomy policy u_r(g) for every goal
  kObservation,  ///< observation sources: proximity, action angles, moving averages
  kEstimation,   ///< intent estimators update their beliefs
  kArbitration,  ///< α from confidence, u_blend
  kController,   ///< resolved-rate control: twist to joint velocities, limits
  kIntegrate,    ///< integrate joint velocities over dt, or send them to the hardware
  kRecord,       ///< bookkeeping that must see the whole tick (metrics, termination checks)
};
inline constexpr int kPhaseCount = 10;

/// The name of a phase, e.g. "estimation".
[[nodiscard]] std::string_view phase_name(Phase phase);

/// What an update asks of the kernel. A failure is an expected runtime outcome (a planner found
/// no path, a watchdog fired), recorded as a status, not thrown.
struct UpdateStatus {
  enum class Kind : std::uint8_t { kContinue, kTerminate, kFail };
  Kind kind = Kind::kContinue;
  std::string message;

  static UpdateStatus ok() { return {}; }
  /// The trial ends after this tick completes (e.g. the goal was reached).
  static UpdateStatus terminate(std::string why) { return {Kind::kTerminate, std::move(why)}; }
  /// The trial ends now, without finishing this tick.
  static UpdateStatus fail(std::string why) { return {Kind::kFail, std::move(why)}; }
};

/// Cells of the current trace row that belong to one component (its declared columns, in order).
class TraceRow {
 public:
  explicit TraceRow(std::span<TraceValue> cells) : cells_(cells) {}
  void set(std::size_t i, TraceValue value) { cells_[i] = value; }
  [[nodiscard]] std::size_t size() const { return cells_.size(); }

 private:
  std::span<TraceValue> cells_;
};

/// A piece of the simulation: const after construction, with every mutable thing in the context.
/// It declares a phase and a rate, and on each tick where its rate fires it updates its slice of
/// the state.
///
/// `update` reads `ctx` and writes `next`. `next` is the state being built during this tick: it
/// already holds what earlier phases wrote (so `ctx.state()` sees them too), and a component
/// writes only its own slice of it. `rng` is the component's own stream, kept in the context.
template <class State>
class Component {
 public:
  Component(std::string name, Phase phase, Rate rate = Rate())
      : name_(std::move(name)), phase_(phase), rate_(rate) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] Rate rate() const { return rate_; }

  virtual UpdateStatus update(const Context<State>& ctx, State* next, RandomStream* rng) const = 0;

  /// Appends the trace columns this component fills (none by default).
  virtual void declare_columns(std::vector<TraceColumn>* /*columns*/) const {}
  /// Fills this component's cells of the row for the tick that just ran.
  virtual void record(const Context<State>& /*ctx*/, TraceRow* /*row*/) const {}

 private:
  std::string name_;
  Phase phase_;
  Rate rate_;
};

}  // namespace telos
