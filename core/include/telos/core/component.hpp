#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "telos/core/check.hpp"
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

/// The writer of one component's cells of the current trace row: cells are appended in the order
/// the component declared its columns (`add` for a value, `skip` for an empty cell), and the
/// kernel checks after `record` that exactly the declared number were written. Writing past the
/// declared columns, or leaving some unwritten, aborts: a row can never shift its cells into
/// another column.
class TraceRow {
 public:
  /// A writer of `cells`, which belong to `columns` (the same count).
  TraceRow(std::span<TraceValue> cells, std::span<const TraceColumn> columns)
      : cells_(cells), columns_(columns) {
    TELOS_CHECK(cells.size() == columns.size(), "one cell per declared column");
  }
  /// Writes the next declared column's cell. @pre a declared column is left (aborts otherwise).
  void add(TraceValue value) {
    TELOS_CHECK(next_ < cells_.size(), "a component wrote more cells than it declared columns");
    cells_[next_++] = value;
  }
  /// Leaves the next `n` declared columns empty this tick.
  void skip(std::size_t n = 1) {
    TELOS_CHECK(n <= cells_.size() - next_, "a component skipped past its declared columns");
    for (std::size_t i = 0; i < n; ++i) cells_[next_++] = std::monostate{};
  }
  /// The column the next `add` fills (for a component that checks its order).
  /// @pre a declared column is left.
  [[nodiscard]] const TraceColumn& next_column() const {
    TELOS_CHECK(next_ < columns_.size(), "no declared column is left");
    return columns_[next_];
  }
  /// The declared column count.
  [[nodiscard]] std::size_t size() const { return cells_.size(); }
  /// How many cells were written (or skipped) so far.
  [[nodiscard]] std::size_t written() const { return next_; }

 private:
  std::span<TraceValue> cells_;
  std::span<const TraceColumn> columns_;
  std::size_t next_ = 0;
};

/// A piece of the simulation: const after construction, with every mutable thing in the context.
/// It declares a phase and a rate, and on each tick where its rate fires it updates its slice of
/// the state.
///
/// The contract is in place and phase-ordered: `state` is the context's one state (the object
/// `ctx.state()` returns), updated during the tick by each component in turn. A component reads
/// what earlier phases of this tick (and earlier ticks) wrote, writes only its own slice, and
/// never reads a slice that a later phase of the same tick writes. `rng` is the component's own
/// stream, kept in the context.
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

  /// Runs this component's part of the tick (see the class comment for what it may touch).
  virtual UpdateStatus update(const Context<State>& ctx, State& state, RandomStream& rng) const = 0;

  /// Appends the trace columns this component fills (none by default).
  virtual void declare_columns(std::vector<TraceColumn>* /*columns*/) const {}
  /// Appends this component's cells of the row for the tick that just ran, one per declared
  /// column, in the declared order.
  virtual void record(const Context<State>& /*ctx*/, TraceRow& /*row*/) const {}

 private:
  std::string name_;
  Phase phase_;
  Rate rate_;
};

}  // namespace telos
