# telos::scenarios_loading — scenario files and their strict loader: the YAML node with its
# file:line:column errors, the name rule, the inference section, `--set` overrides, fit files.
telos_library(scenarios_loading
  SOURCES
    src/fit_file.cpp
    src/inference_section.cpp
    src/name_rule.cpp
    src/scenario.cpp
    src/scenario_file.cpp
    src/yaml_node.cpp
  DEPS
    telos::models telos::core yaml-cpp
)
target_link_libraries(telos_scenarios_loading PRIVATE nlohmann_json::nlohmann_json)
