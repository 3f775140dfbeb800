#include "telos/scenarios/shared_references.hpp"

#include <utility>

#include "telos/core/format_double.hpp"

namespace telos::scenarios {

std::string reference_key(const Scenario& scenario) {
  std::string key = "scene " + std::to_string(scenario.scene.content_hash()) + "\nstart";
  for (Eigen::Index j = 0; j < scenario.start.size(); ++j) {
    key += ' ';
    append_double(key, scenario.start[j]);
  }
  key += "\ngripper ";
  append_double(key, scenario.start_gripper);
  const PlannerSettings& p = scenario.planner;
  key += "\nplanner " + p.name + " " + std::to_string(p.max_iterations) + " ";
  append_double(key, p.approach_offset_m);
  key += " " + std::to_string(p.seed) + "\ndt ";
  append_double(key, scenario.trial.dt_s);
  return key;
}

std::shared_ptr<const Simulation> SharedReferences::simulation(Scenario scenario) {
  const std::string key = reference_key(scenario);
  if (auto references = providers_.find(key)) {
    return std::make_shared<const Simulation>(std::move(scenario), SimulationOptions{},
                                              std::move(references));
  }
  // Planned outside the lock; two threads may plan the same key, with identical results.
  auto sim = std::make_shared<const Simulation>(std::move(scenario));
  providers_.insert(key, sim->references());
  return sim;
}

}  // namespace telos::scenarios
