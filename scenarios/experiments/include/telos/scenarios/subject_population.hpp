#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "telos/scenarios/study_spec.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// One simulated subject: who it is and the operator parameters it drew.
struct Subject {
  std::string id;             ///< "<group>-<interface>-<NN>", NN from 01: unique in a study
  std::size_t group = 0;      ///< index into `StudySpec::groups`
  std::size_t interface = 0;  ///< index into `StudySpec::interfaces`
  std::size_t number = 0;     ///< 1-based within its (group, interface)
  /// (key, value) of every drawn parameter, in the group's order.
  std::vector<std::pair<std::string, double>> params;

  /// The scenario overrides that make a scenario's operator this subject: the profile, the
  /// group's operator model when it names one, then `operator.params.<key>=<value>` (values in
  /// shortest round-trip form).
  [[nodiscard]] std::vector<Override> overrides(const StudySpec& spec) const;

  friend bool operator==(const Subject&, const Subject&) = default;
};

/// The subject `number` (1-based) of `group` on `interface`. Its parameters come from a stream
/// derived from (study seed, subject id) only, one child stream per parameter key, so neither
/// another subject, nor the count of any group, nor a parameter added to the group changes them.
/// @pre group < spec.groups.size(), interface < spec.interfaces.size(), number >= 1.
[[nodiscard]] Subject draw_subject(const StudySpec& spec, std::size_t group, std::size_t interface,
                                   std::size_t number);

/// Every subject of the study, by group, then interface, then number (the study's order).
[[nodiscard]] std::vector<Subject> draw_population(const StudySpec& spec);

}  // namespace telos::scenarios
