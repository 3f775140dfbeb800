#pragma once
/// @file The tick kernel: a fixed set of const components stepped over a `Context`.
///
/// One tick, as `Kernel::step` runs it:
///
///     for phase in [plant, perception, operator, autonomy, observation, estimation,
///                   arbitration, controller, integrate, record]:      // Phase, in this order
///       for component in components of phase (in the order they were added):
///         if component.rate.fires(tick):
///           status = component.update(ctx, state, stream[component])   // in place
///           if status is fail: return failed(status.message)        // tick not completed
///           if status is terminate: remember it
///     if a sink is attached:
///       row = [t] + each component's record(ctx) cells, in run order
///                                         // (each checked against its declared column count)
///       sink.write_row(row)
///     tick += 1
///     return terminated if any component asked to, else running
///
/// A component reads only what earlier phases of the same tick (and earlier ticks) wrote. The
/// kernel itself is immutable once built and holds no run state, so one kernel can step many
/// contexts, on many threads. A step allocates nothing on the heap.
///
/// The step loop, `Kernel::run`, in the manner of a simulator with a monitor:
///
///     loop:
///       if hooks.before_tick(ctx) is stop: return the last status   // pacing: when, never what
///       status = step(ctx, hooks.sink)
///       if hooks.monitor(ctx, status) is stop: return status
///
/// The monitor sees every tick's status and the context after it, and decides whether the run
/// goes on; `before_tick` may also end it before a tick begins (a wall-clock pacer that fell too
/// far behind, a stop signal or a robot-link fault read after the wait: the tick must not run).
/// A caller that needs to know why the run stopped keeps that in its hooks. Every run
/// of a trial (a simulation, the study's captured runs, hardware in the loop with a wall-clock
/// pacer in `before_tick`) is this one loop.

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "telos/core/check.hpp"
#include "telos/core/component.hpp"
#include "telos/core/context.hpp"
#include "telos/core/trace_sink.hpp"

namespace telos {

/// The outcome of `Kernel::step` and `Kernel::run_until`.
struct KernelStatus {
  enum class Kind : std::uint8_t {
    kRunning,             ///< the limit was reached and nothing asked to stop
    kReachedTermination,  ///< a component asked to end the run; `message` says which and why
    kStopped,             ///< a stop predicate or monitor ended the run (no component asked)
    kFailed,              ///< a component failed; `message` says why
  };
  Kind kind = Kind::kRunning;
  std::string message;
  std::int64_t tick = 0;  ///< the tick at which the status arose

  [[nodiscard]] bool running() const { return kind == Kind::kRunning; }
};

/// Seeds of one run: every component's stream derives from (root seed, name, trial index).
struct RunSeed {
  std::uint64_t root = 0;
  std::uint64_t trial = 0;
};

/// Called around every component update of `Kernel::step`, for profilers. The kernel never reads
/// a clock itself.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void before_update(std::size_t component) = 0;
  virtual void after_update(std::size_t component) = 0;
};

/// What a run's monitor decides after each tick.
enum class MonitorDecision : std::uint8_t { kContinue, kStop };

/// The hooks of `Kernel::run`.
template <class State>
struct RunHooks {
  /// Receives every tick's row when set (call `Kernel::begin_trace` first).
  TraceSink* sink = nullptr;
  /// Called before every tick, e.g. a pacer waiting for the wall clock. It may wait, and it may end
  /// the run before the tick begins (`kStop`: the tick does not run); it must not change what the
  /// tick does. Unset: every tick runs at once.
  std::function<MonitorDecision(const Context<State>&)> before_tick;
  /// Called after every tick with its status; the run ends when it says `kStop`.
  /// Required: a run without one would never end by itself.
  std::function<MonitorDecision(const Context<State>&, const KernelStatus&)> monitor;
};

template <class State>
class Kernel {
 public:
  using ComponentPtr = std::unique_ptr<const Component<State>>;

  explicit Kernel(Clock clock = Clock()) : clock_(clock) {}

  /// Adds a component; components run by phase, then in the order they were added.
  /// @pre its name is unique in this kernel (aborts otherwise).
  const Component<State>& add(ComponentPtr component) {
    TELOS_CHECK(component != nullptr, "null component");
    for (const auto& c : components_) {
      TELOS_CHECK(c->name() != component->name(), "component names must be unique");
    }
    const auto phase = component->phase();
    const auto at = std::upper_bound(components_.begin(), components_.end(), phase,
                                     [](Phase p, const ComponentPtr& c) { return p < c->phase(); });
    const auto& added = **components_.insert(at, std::move(component));
    columns_.clear();
    columns_.push_back({"t", "s", "simulation time, tick * dt"});
    column_offsets_.clear();
    for (const auto& c : components_) {
      column_offsets_.push_back(columns_.size());
      c->declare_columns(&columns_);
    }
    column_offsets_.push_back(columns_.size());
    return added;
  }

  [[nodiscard]] const Clock& clock() const { return clock_; }
  [[nodiscard]] std::size_t size() const { return components_.size(); }
  [[nodiscard]] const Component<State>& component(std::size_t i) const { return *components_[i]; }
  /// Every trace column: `t`, then each component's, in run order.
  [[nodiscard]] const std::vector<TraceColumn>& columns() const { return columns_; }

  /// A context at tick 0 holding `initial`, with one stream per component.
  [[nodiscard]] Context<State> make_context(State initial, RunSeed seed = {}) const {
    Context<State> ctx(clock_, std::move(initial), seed.root, seed.trial);
    ctx.streams_.reserve(components_.size());
    for (const auto& c : components_) {
      ctx.streams_.push_back(RandomStream::derive(seed.root, c->name(), seed.trial));
    }
    ctx.row_.assign(columns_.size(), TraceValue{});
    return ctx;
  }

  /// Runs one tick. `sink`, if given, receives the tick's row (call `begin_trace` first);
  /// `observer`, if given, is told before and after each update.
  /// @pre `ctx` was made by this kernel.
  KernelStatus step(Context<State>& ctx, TraceSink* sink = nullptr,
                    StepObserver* observer = nullptr) const {
    TELOS_CHECK(ctx.streams_.size() == components_.size(), "context made by another kernel");
    const std::int64_t tick = ctx.tick_;
    bool terminate = false;
    KernelStatus status;
    for (std::size_t i = 0; i < components_.size(); ++i) {
      const Component<State>& c = *components_[i];
      if (!c.rate().fires(tick)) continue;
      if (observer != nullptr) observer->before_update(i);
      UpdateStatus s = c.update(ctx, ctx.state_, ctx.streams_[i]);
      if (observer != nullptr) observer->after_update(i);
      if (s.kind == UpdateStatus::Kind::kFail) {
        return {KernelStatus::Kind::kFailed, c.name() + ": " + s.message, tick};
      }
      if (s.kind == UpdateStatus::Kind::kTerminate && !terminate) {
        terminate = true;
        status.message = c.name() + ": " + s.message;
      }
    }
    if (sink != nullptr) {
      ctx.row_[0] = ctx.time();
      for (std::size_t i = 0; i < components_.size(); ++i) {
        const std::size_t begin = column_offsets_[i];
        const std::size_t count = column_offsets_[i + 1] - begin;
        TraceRow row(std::span<TraceValue>(ctx.row_).subspan(begin, count),
                     std::span<const TraceColumn>(columns_).subspan(begin, count));
        components_[i]->record(ctx, row);
        TELOS_CHECK(row.written() == count, "a component wrote fewer cells than it declared");
      }
      sink->write_row(ctx.row_);
    }
    ++ctx.tick_;
    status.tick = tick;
    status.kind =
        terminate ? KernelStatus::Kind::kReachedTermination : KernelStatus::Kind::kRunning;
    return status;
  }

  /// Tells `sink` the trace's columns. Call once before the first `step` that records.
  void begin_trace(TraceSink& sink) const { sink.begin(columns_); }

  /// The step loop (see the file comment): `before_tick`, `step`, `monitor`, until the monitor
  /// or `before_tick` says stop. Returns the status of the last tick stepped (`kStopped` at the
  /// context's tick when `before_tick` stopped the run before any tick).
  /// @pre `hooks.monitor` is set.
  KernelStatus run(Context<State>& ctx, const RunHooks<State>& hooks) const {
    TELOS_CHECK(static_cast<bool>(hooks.monitor), "a run needs a monitor to end");
    KernelStatus last{KernelStatus::Kind::kStopped, "", ctx.tick()};
    for (;;) {
      if (hooks.before_tick && hooks.before_tick(ctx) == MonitorDecision::kStop) return last;
      last = step(ctx, hooks.sink);
      if (hooks.monitor(ctx, last) == MonitorDecision::kStop) return last;
    }
  }

  /// Steps until the context's tick reaches `end_tick` (exclusive), a component terminates or
  /// fails, or `stop(ctx)` returns true after a tick (then the status is `kStopped`). The loop
  /// is `run` with a monitor that checks those three.
  KernelStatus run_until(Context<State>& ctx, std::int64_t end_tick, TraceSink* sink = nullptr,
                         const std::function<bool(const Context<State>&)>& stop = {}) const {
    KernelStatus last{KernelStatus::Kind::kRunning, "", ctx.tick()};
    if (ctx.tick() >= end_tick) return last;
    RunHooks<State> hooks;
    hooks.sink = sink;
    hooks.monitor = [&](const Context<State>& c, const KernelStatus& status) {
      last = status;
      if (!status.running()) return MonitorDecision::kStop;
      if (stop && stop(c)) {
        last = {KernelStatus::Kind::kStopped, "stop condition", status.tick};
        return MonitorDecision::kStop;
      }
      return c.tick() < end_tick ? MonitorDecision::kContinue : MonitorDecision::kStop;
    };
    (void)run(ctx, hooks);
    return last;
  }

 private:
  Clock clock_;
  std::vector<ComponentPtr> components_;
  std::vector<TraceColumn> columns_{{"t", "s", "simulation time, tick * dt"}};
  std::vector<std::size_t> column_offsets_{1};
};

}  // namespace telos
