#pragma once
/// @file The tick kernel: a fixed set of const components stepped over a `Context`.
///
/// One tick, as `Kernel::step` runs it:
///
///     for phase in [plant, perception, operator, autonomy, observation, estimation,
///                   arbitration, controller, integrate, record]:      // Phase, in this order
///       for component in components of phase (in the order they were added):
///         if component.rate.fires(tick):
///           status = component.update(ctx, &state, &stream[component])
///           if status is fail: return failed(status.message)        // tick not completed
///           if status is terminate: remember it
///     if a sink is attached:
///       row = [t] + each component's record(ctx) cells, in run order
///       sink.write_row(row)
///     tick += 1
///     return terminated if any component asked to, else running
///
/// A component reads only what earlier phases of the same tick (and earlier ticks) wrote. The
/// kernel itself is immutable once built and holds no run state, so one kernel can step many
/// contexts, on many threads. A step allocates nothing on the heap.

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
    kReachedTermination,  ///< a component or the predicate ended the run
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
      UpdateStatus s = c.update(ctx, &ctx.state_, &ctx.streams_[i]);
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
        TraceRow row(
            std::span<TraceValue>(ctx.row_).subspan(begin, column_offsets_[i + 1] - begin));
        components_[i]->record(ctx, &row);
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

  /// Steps until the context's tick reaches `end_tick` (exclusive), a component terminates or
  /// fails, or `stop(ctx)` returns true after a tick.
  KernelStatus run_until(Context<State>& ctx, std::int64_t end_tick, TraceSink* sink = nullptr,
                         const std::function<bool(const Context<State>&)>& stop = {}) const {
    KernelStatus status{KernelStatus::Kind::kRunning, "", ctx.tick()};
    while (ctx.tick() < end_tick) {
      status = step(ctx, sink);
      if (!status.running()) return status;
      if (stop && stop(ctx)) {
        return {KernelStatus::Kind::kReachedTermination, "stop condition", status.tick};
      }
    }
    return status;
  }

 private:
  Clock clock_;
  std::vector<ComponentPtr> components_;
  std::vector<TraceColumn> columns_{{"t", "s", "simulation time, tick * dt"}};
  std::vector<std::size_t> column_offsets_{1};
};

}  // namespace telos
