// libFuzzer entry point for the scenario loader (built by the `fuzz` preset, and run over its
// corpus by `scenarios.fuzz_corpus` in every build): any text is either a scenario or a
// `telos::InputError`; any other exception, a crash, a sanitizer report or a hang is a bug. Each
// input is read as a scenario and as a goal file; a scenario that loads is emitted as YAML again,
// which must load too.
#include <cstddef>
#include <cstdint>
#include <string>

#include "telos/core/input_error.hpp"
#include "telos/scenarios/inference_section.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace {

void load(const std::string& text, bool goal_file) {
  const auto root = telos::scenarios::YamlNode::load_string(text, "fuzz.yaml");
  if (goal_file) {
    if (!root.is_map()) root.fail("expected a map with a 'goals' list");
    const auto goals = telos::scenarios::read_goals(root.at("goals"), {"object"});
    if (const auto section = root.find("inference")) {
      (void)telos::scenarios::read_inference(*section, goals.size());
    }
    return;
  }
  (void)telos::scenarios::read_scenario(root);
  // What loaded emits as YAML that loads to the same document.
  (void)telos::scenarios::read_scenario(
      telos::scenarios::YamlNode::load_string(root.emit(), "fuzz-emitted.yaml"));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool goal_file : {false, true}) {
    try {
      load(text, goal_file);
    } catch (const telos::InputError&) {
      // The expected outcome for bad input.
    }
  }
  return 0;
}
