telos_test(telos_scenarios_tests
  SOURCES
    hil_trial_test.cpp
    inference_section_test.cpp
    name_rule_test.cpp
    realism_test.cpp
    scenario_file_test.cpp
    scenario_test.cpp
    shared_references_test.cpp
    simulation_test.cpp
    trial_monitor_test.cpp
    trial_status_test.cpp
    yaml_node_test.cpp
  DEPS telos::scenarios
)
# Its own binary: support/counting_new.cpp replaces the global operator new to count
# allocations.
telos_test(telos_simulation_allocation_tests
  SOURCES simulation_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_new.cpp
  DEPS telos::scenarios
)
add_subdirectory(sweep)
# `telos study`: the study file, the population, the plan, β* per subject, the runner.
telos_test(telos_study_tests
  SOURCES study_test.cpp
  DEPS telos::scenarios
)
# `telos replay`: the trace reader, the page data and the page assembly (docs/replay.md).
telos_test(telos_replay_tests
  SOURCES replay_test.cpp
  DEPS telos::scenarios
)
# An HIL tick against the UDP link allocates nothing: its own binary, since
# support/counting_new.cpp replaces the global operator new.
telos_test(telos_hil_allocation_tests
  SOURCES hil_tick_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_new.cpp
  DEPS telos::scenarios
)
add_subdirectory(fuzz)
