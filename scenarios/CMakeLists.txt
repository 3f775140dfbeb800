# telos::scenarios — scenario files, their strict loader, and the simulation they compose.
# Each area lists its sources in src/<area>.cmake (target_sources on telos_scenarios).
telos_library(scenarios
  SOURCES
    src/action_evidence.cpp
    src/name_rule.cpp
    src/yaml_node.cpp
  DEPS
    telos::hardware telos::planners telos::models telos::core yaml-cpp
)
foreach(area inference_section scenario simulation sweep study replay)
  include(src/${area}.cmake OPTIONAL)
endforeach()
