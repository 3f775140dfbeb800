#pragma once
// A small stochastic system for kernel tests: a random walk per component and a log of which
// component ran on which tick.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "telos/core/kernel.hpp"

namespace telos::testing {

struct ToyState {
  std::array<double, 16> walk{};  // one random walk per component id
  std::vector<std::int64_t> log;  // (tick * 64 + id) for every update, when enabled
  bool keep_log = false;
};

class RandomWalk final : public Component<ToyState> {
 public:
  RandomWalk(int id, Phase phase, Rate rate)
      : Component<ToyState>("walk" + std::to_string(id), phase, rate), id_(id) {}

  UpdateStatus update(const Context<ToyState>& ctx, ToyState& state,
                      RandomStream& rng) const override {
    state.walk[static_cast<std::size_t>(id_)] += 0.1 * rng.normal();
    if (state.keep_log) state.log.push_back(ctx.tick() * 64 + id_);
    return UpdateStatus::ok();
  }
  void declare_columns(std::vector<TraceColumn>* columns) const override {
    columns->push_back({name(), "m", "a random walk"});
  }
  void record(const Context<ToyState>& ctx, TraceRow& row) const override {
    row.add(ctx.state().walk[static_cast<std::size_t>(id_)]);
  }

 private:
  int id_;
};

/// A kernel of `n` random walks, all in the estimation phase, every tick.
inline Kernel<ToyState> make_walks(int n) {
  Kernel<ToyState> kernel;
  for (int i = 0; i < n; ++i) {
    kernel.add(std::make_unique<RandomWalk>(i, Phase::kEstimation, Rate()));
  }
  return kernel;
}

}  // namespace telos::testing
