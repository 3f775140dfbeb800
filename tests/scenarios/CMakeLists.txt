telos_test(telos_scenarios_tests
  SOURCES
    yaml_node_test.cpp
  DEPS telos::scenarios
)
add_subdirectory(sweep)
