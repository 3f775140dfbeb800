#pragma once
// Toy trial runners for the sweep tests, the kill/resume child process and the benchmark: cheap,
// deterministic functions of (cell values, seed) that stand in for a whole simulation.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "telos/core/input_error.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/scenarios/trial_runner.hpp"

namespace telos::scenarios::testing {

struct ToyOptions {
  std::string hash = "toy-scenario";
  std::chrono::microseconds delay{0};  ///< sleep per trial (to interleave threads)
  std::size_t spin = 0;                ///< RandomStream draws per trial (CPU-bound work)
  std::string reject{};        ///< "key" or "key=value": such an override is rejected (InputError)
  std::string throw_on{};      ///< "key=value": trials of that cell throw runtime_error
  bool paper_metrics = false;  ///< emit the simulation's metric names
};

/// A trial whose metrics depend on every cell value and on the seed.
class ToyTrialRunner final : public TrialRunner {
 public:
  explicit ToyTrialRunner(ToyOptions options = {}) : options_(std::move(options)) {}

  [[nodiscard]] TrialOutcome run(const std::vector<Override>& cell,
                                 std::uint64_t seed) const override {
    double sum = 0.0;
    double delta = 0.1;
    double beta = 1.0;
    std::string assistance = "none";
    for (const auto& o : cell) {
      if (o.path == options_.reject || o.path + "=" + o.value == options_.reject) {
        throw InputError({"--grid " + o.path}, o.path + ": unknown key");
      }
      if (o.path + "=" + o.value == options_.throw_on) throw std::runtime_error("toy failure");
      char* end = nullptr;
      const double v = std::strtod(o.value.c_str(), &end);
      if (*end == '\0') {
        sum += v;
        if (o.path == "inference.delta") delta = v;
        if (o.path == "inference.beta") beta = v;
      } else if (o.path.rfind("assistance", 0) == 0) {
        assistance = o.value;
      }
    }
    if (options_.delay.count() > 0) std::this_thread::sleep_for(options_.delay);
    RandomStream rng(seed);
    double work = 0.0;
    for (std::size_t i = 0; i < options_.spin; ++i) work += rng.uniform();
    TrialOutcome out;
    out.status = rng.uniform() < 0.8 ? TrialStatus::goal_reached() : TrialStatus::time_limit();
    if (!options_.paper_metrics) {
      out.metrics.emplace_back("toy.score", sum + rng.normal());
      out.metrics.emplace_back("toy.uniform", rng.uniform());
      out.metrics.emplace_back("toy.work", work);
      out.metrics.emplace_back("toy.seed_mod_1000", static_cast<double>(seed % 1000));
      return out;
    }
    // Plausible shapes: rbii-2 best near delta 0.1 and beta 2; curves rise with progress.
    for (const char* e : {"amnesic", "memory", "rbii-1", "rbii-2"}) {
      const std::string name(e);
      const double skill = name == "amnesic"  ? 30.0
                           : name == "memory" ? 55.0
                           : name == "rbii-1"
                               ? 50.0
                               : 70.0 - 40.0 * std::abs(delta - 0.1) - 3.0 * std::abs(beta - 2.0);
      const double cc = std::clamp(skill + 8.0 * rng.normal(), 0.0, 100.0);
      const double ic = std::clamp(0.3 * (100.0 - cc) + 3.0 * rng.normal(), 0.0, 100.0 - cc);
      out.metrics.emplace_back(name + ".correct_confident_pct", cc);
      out.metrics.emplace_back(name + ".incorrect_confident_pct", ic);
      out.metrics.emplace_back(name + ".uncertain_pct", 100.0 - cc - ic);
      const double ll = 2.0 - cc / 60.0 + 0.1 * rng.uniform();
      if (name != "amnesic") out.metrics.emplace_back(name + ".log_loss", ll);
      for (int p = 10; p <= 100; p += 10) {
        out.metrics.emplace_back(name + ".correct_confident_pct_at_" + std::to_string(p),
                                 cc * p / 100.0);
        if (name != "amnesic") {
          out.metrics.emplace_back(name + ".log_loss_at_" + std::to_string(p), ll * (1.5 - p / 200.0));
        }
      }
    }
    const double speedup = assistance == "none" ? 1.0 : assistance == "rbii-1" ? 0.8 : 0.7;
    out.metrics.emplace_back("task.time_s", 40.0 * speedup + 5.0 * rng.uniform());
    out.metrics.emplace_back("task.mode_switches", std::round(12.0 * speedup + 3 * rng.uniform()));
    out.metrics.emplace_back("task.collisions", 0.0);
    out.metrics.emplace_back("task.completed", out.status.kind == TrialStatus::Kind::kGoalReached ? 1.0 : 0.0);
    return out;
  }

  [[nodiscard]] std::string scenario_hash() const override { return options_.hash; }

 private:
  ToyOptions options_;
};

}  // namespace telos::scenarios::testing
