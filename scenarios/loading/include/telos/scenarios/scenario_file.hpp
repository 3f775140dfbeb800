#pragma once

#include <filesystem>
#include <vector>

#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// A scenario file read and parsed once, to make many `Scenario`s from it, each with its own
/// overrides: a study runs the same few files thousands of times. `scenario(overrides)` is
/// exactly `load_scenario(path, overrides)` (the same values, the same content hash, the same
/// message for a bad file or a bad override), without reading or parsing the file again; a
/// change to the file on disk after the constructor is not seen. Immutable: several threads may
/// make scenarios from one `ScenarioFile` at once.
class ScenarioFile {
 public:
  /// Reads and parses `path`. Throws `telos::InputError` as `load_scenario` does for a file that
  /// cannot be read, is not valid YAML or has a key twice.
  explicit ScenarioFile(const std::filesystem::path& path);

  /// `load_scenario(path(), overrides)`: throws `telos::InputError` as it does.
  [[nodiscard]] Scenario scenario(const std::vector<Override>& overrides = {}) const;

  /// True when each scenario is made from a copy of the parsed file; false when the file is
  /// parsed again for each (a file with an alias: an override through it changes both places).
  [[nodiscard]] bool copies_parsed_file() const { return document_.copies_parsed_tree(); }

  /// The file, as given to the constructor (each `Scenario::source` reads so).
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  YamlNode document_;  // a root of `YamlNode::load_reusable`
};

}  // namespace telos::scenarios
