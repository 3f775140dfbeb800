#pragma once

#include <memory>
#include <string>

#include "telos/core/shared_cache.hpp"
#include "telos/models/operator/operator_reference.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"

namespace telos::scenarios {

/// Everything a scenario's references are planned from, as text: the scene's content hash
/// (world and goals), the start joints and gripper, the planner settings (name, iteration limit,
/// approach offset, seed) and the tick length. Two scenarios with the same key plan the same
/// references (a plan depends only on its request); operator, inference, assistance, interface
/// and trial-length values do not enter it. Numbers are written exactly (`format_double`).
[[nodiscard]] std::string reference_key(const Scenario& scenario);

/// The planned references of a sweep's cells or a study's trials, shared by every simulation
/// whose scenario has the same `reference_key`: a scenario planned once serves every variant of
/// it that changes only what references do not depend on. Thread-safe.
class SharedReferences {
 public:
  /// The simulation of `scenario`, with the references of an earlier simulation of the same
  /// `reference_key` (planned here when there is none). Two threads may plan the same key at
  /// once, with identical results; the first one stored is kept. Throws what `Simulation`'s
  /// constructor throws.
  [[nodiscard]] std::shared_ptr<const Simulation> simulation(Scenario scenario);

 private:
  SharedCache<models::ReferenceProvider> providers_;
};

}  // namespace telos::scenarios
