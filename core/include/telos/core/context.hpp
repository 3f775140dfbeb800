#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "telos/core/check.hpp"
#include "telos/core/clock.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/core/trace_sink.hpp"

namespace telos {

template <class State>
class Kernel;

/// Everything that changes during a run: the tick, the state, and each component's random
/// stream. A context is a value: copy it to snapshot a run, and stepping the copy replays it.
/// Made by `Kernel::make_context`, which derives one stream per component.
template <class State>
class Context {
 public:
  [[nodiscard]] std::int64_t tick() const { return tick_; }
  [[nodiscard]] double time() const { return clock_.time(tick_); }
  [[nodiscard]] const Clock& clock() const { return clock_; }
  /// The state, read-only: a run's state is set once, by `Kernel::make_context(initial)`, and
  /// afterwards written only by the components, through the `state` that `Component::update`
  /// is handed. There is no mutable accessor, so nothing outside the step (a CLI, a pacing
  /// loop, a monitor) can write it behind the components' backs.
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] std::uint64_t root_seed() const { return root_seed_; }
  [[nodiscard]] std::uint64_t trial_index() const { return trial_index_; }
  /// The stream of component number `i` (in the kernel's run order).
  [[nodiscard]] const RandomStream& stream(std::size_t i) const { return streams_.at(i); }

 private:
  friend class Kernel<State>;
  Context(Clock clock, State initial, std::uint64_t root_seed, std::uint64_t trial_index)
      : clock_(clock),
        state_(std::move(initial)),
        root_seed_(root_seed),
        trial_index_(trial_index) {}

  Clock clock_;
  std::int64_t tick_ = 0;
  State state_;
  std::uint64_t root_seed_;
  std::uint64_t trial_index_;
  std::vector<RandomStream> streams_;
  std::vector<TraceValue> row_;  // the trace row being filled; sized once
};

}  // namespace telos
