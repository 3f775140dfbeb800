#include "telos/scenarios/scenario_file.hpp"

namespace telos::scenarios {

ScenarioFile::ScenarioFile(const std::filesystem::path& path)
    : path_(path), document_(YamlNode::load_reusable(path)) {}

Scenario ScenarioFile::scenario(const std::vector<Override>& overrides) const {
  return read_scenario(document_.with_overrides(overrides));
}

}  // namespace telos::scenarios
