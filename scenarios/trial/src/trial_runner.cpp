#include "telos/scenarios/trial_runner.hpp"

#include "telos/core/shared_cache.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/shared_references.hpp"
#include "telos/scenarios/simulation.hpp"

namespace telos::scenarios {

namespace {

/// Runs trials of one scenario file: the base simulation is built once (its references planned
/// once); a cell with overrides builds its own simulation from the file with the cell's values
/// added, cached per distinct cell, and reuses the references of every earlier simulation with
/// the same `reference_key` (a cell of inference or assistance values plans nothing).
class ScenarioTrialRunner final : public TrialRunner {
 public:
  ScenarioTrialRunner(std::filesystem::path path, std::vector<Override> overrides)
      : path_(std::move(path)), base_overrides_(std::move(overrides)) {
    base_ = references_.simulation(load_scenario(path_, base_overrides_));
  }

  TrialOutcome run(const std::vector<Override>& cell, std::uint64_t seed) const override {
    const auto sim = simulation_for(cell);
    const TrialResult r = sim->run(seed);
    return {r.status, r.metric_list()};
  }

  std::string scenario_hash() const override { return base_->scenario().content_hash; }

 private:
  std::shared_ptr<const Simulation> simulation_for(const std::vector<Override>& cell) const {
    if (cell.empty()) return base_;
    std::string key;
    for (const auto& o : cell) key += o.path + "=" + o.value + "\n";
    if (auto hit = cells_.find(key)) return hit;
    std::vector<Override> all = base_overrides_;
    all.insert(all.end(), cell.begin(), cell.end());
    // Built outside the lock; two threads may build the same cell, with identical results.
    return cells_.insert(key, references_.simulation(load_scenario(path_, all)));
  }

  std::filesystem::path path_;
  std::vector<Override> base_overrides_;
  mutable SharedReferences references_;
  std::shared_ptr<const Simulation> base_;
  mutable SharedCache<Simulation> cells_;
};

}  // namespace

std::unique_ptr<TrialRunner> make_trial_runner(const std::filesystem::path& path,
                                               const std::vector<Override>& overrides) {
  return std::make_unique<ScenarioTrialRunner>(path, overrides);
}

}  // namespace telos::scenarios
