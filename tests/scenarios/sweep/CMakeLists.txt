# The sweep engine's tests: a separate binary, plus a toy sweep as a child process (killed and
# resumed by resume_after_kill_test) and the plot scripts' rendering test.
add_executable(sweep_toy_tool sweep_toy_tool.cpp)
target_link_libraries(sweep_toy_tool PRIVATE telos::scenarios)
target_include_directories(sweep_toy_tool PRIVATE ${PROJECT_SOURCE_DIR}/tests)
telos_warnings(sweep_toy_tool)

telos_test(telos_sweep_tests
  SOURCES
    results_database_test.cpp
    resume_after_kill_test.cpp
    sweep_grid_test.cpp
    sweep_progress_test.cpp
    sweep_runner_test.cpp
    sweep_spec_test.cpp
    sweep_summary_test.cpp
    thread_pool_test.cpp
  DEPS telos::scenarios SQLite::SQLite3
)
target_compile_definitions(telos_sweep_tests
                           PRIVATE TELOS_SWEEP_TOY_TOOL="$<TARGET_FILE:sweep_toy_tool>")
add_dependencies(telos_sweep_tests sweep_toy_tool)

# The plots: rendered by Debian's Python (matplotlib, Agg) from a toy database and JSON files.
add_test(NAME sweep_plots
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_results_test.py
                 --script ${PROJECT_SOURCE_DIR}/tools/plot_results.py
                 --toy-tool $<TARGET_FILE:sweep_toy_tool>
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/plots)
set_tests_properties(sweep_plots PROPERTIES ENVIRONMENT "MPLBACKEND=Agg" TIMEOUT 120)

# The CLI with a toy make_trial_runner (toy_make_trial_runner.cpp), so that resuming, threads
# and bad arguments are tested on trials that take microseconds; the real runner's sweeps are
# tested in tests/tools.
add_executable(telos_sweep_cli
  ${PROJECT_SOURCE_DIR}/tools/telos/main.cpp
  ${PROJECT_SOURCE_DIR}/tools/telos/command_registry.cpp
  ${PROJECT_SOURCE_DIR}/tools/telos/command_sweep.cpp
  toy_make_trial_runner.cpp
)
target_include_directories(telos_sweep_cli PRIVATE ${PROJECT_SOURCE_DIR}/tools
                                                   ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(telos_sweep_cli PRIVATE telos::scenarios CLI11::CLI11)
target_compile_definitions(telos_sweep_cli PRIVATE TELOS_VERSION="${PROJECT_VERSION}")
telos_warnings(telos_sweep_cli)
set(_telos_sweep_cli $<TARGET_FILE:telos_sweep_cli>)
set(_telos_sweep_cli_is_toy 1)
add_test(NAME sweep_cli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.py
                 --telos ${_telos_sweep_cli} --toy ${_telos_sweep_cli_is_toy}
                 --toy-tool $<TARGET_FILE:sweep_toy_tool>
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(sweep_cli PROPERTIES TIMEOUT 120)
