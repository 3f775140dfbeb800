telos_test(telos_scenarios_tests
  SOURCES
    inference_section_test.cpp
    scenario_test.cpp
    simulation_test.cpp
    yaml_node_test.cpp
  DEPS telos::scenarios
)
add_subdirectory(sweep)
