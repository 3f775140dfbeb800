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
    sweep_merge_test.cpp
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

# The CLI with its sweep command given a toy trial runner (toy_sweep_command.cpp registers it in
# place of register_sweep.cpp), so that resuming, threads and bad arguments are tested on trials
# that take microseconds; the real runner's sweeps are tested in tests/tools.
add_executable(telos_sweep_cli
  ${PROJECT_SOURCE_DIR}/tools/telos/main.cpp
  ${PROJECT_SOURCE_DIR}/tools/telos/child_process.cpp
  ${PROJECT_SOURCE_DIR}/tools/telos/command_registry.cpp
  ${PROJECT_SOURCE_DIR}/tools/telos/phase_timeline.cpp
  ${PROJECT_SOURCE_DIR}/tools/telos/command_merge.cpp
  ${PROJECT_SOURCE_DIR}/tools/telos/command_sweep.cpp
  ${PROJECT_SOURCE_DIR}/tools/telos/seed_option.cpp
  ${PROJECT_SOURCE_DIR}/tools/telos/set_option.cpp
  ${PROJECT_SOURCE_DIR}/tools/telos/startup_heap.cpp
  toy_sweep_command.cpp
)
target_include_directories(telos_sweep_cli PRIVATE ${PROJECT_SOURCE_DIR}/tools
                                                   ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(telos_sweep_cli PRIVATE telos::sweep_mpi telos::scenarios CLI11::CLI11)
target_compile_definitions(telos_sweep_cli PRIVATE TELOS_VERSION="${PROJECT_VERSION}"
                                                   TELOS_SWEEP_MPI_IN_PROCESS=1)
telos_warnings(telos_sweep_cli)
set(_telos_sweep_cli $<TARGET_FILE:telos_sweep_cli>)
set(_telos_sweep_cli_is_toy 1)
add_test(NAME sweep_cli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.py
                 --telos ${_telos_sweep_cli} --toy ${_telos_sweep_cli_is_toy}
                 --toy-tool $<TARGET_FILE:sweep_toy_tool>
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(sweep_cli PROPERTIES TIMEOUT 120)

# `telos sweep` under mpirun (docs/distributed.md), when CMake found MPI: the toy CLI under
# `mpirun --oversubscribe -np 2|3` on this machine only (shared memory, mpirun's channel on lo).
get_property(_telos_have_mpi GLOBAL PROPERTY TELOS_HAVE_MPI)
if(_telos_have_mpi)
  find_package(MPI COMPONENTS CXX QUIET)
  target_link_libraries(telos_sweep_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(telos_sweep_cli PRIVATE TELOS_HAVE_MPI=1)
  set(_telos_sanitized 0)
  if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
    set(_telos_sanitized 1)
  endif()
  foreach(_case three_ranks_store_the_single_process_rows
                two_ranks_with_worker_threads_store_the_single_process_rows
                a_shard_under_mpi_holds_the_single_process_rows_of_its_slice
                a_worker_aborting_the_job_leaves_a_database_the_next_run_completes
                a_database_of_another_sweep_is_refused_once
                a_damaged_database_is_refused_once_naming_the_row)
    add_test(NAME sweep_mpi_${_case}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_mpi_test.py
                     --telos $<TARGET_FILE:telos_sweep_cli> --mpirun ${MPIEXEC_EXECUTABLE}
                     --sanitized ${_telos_sanitized}
                     --workdir ${CMAKE_CURRENT_BINARY_DIR}/mpi/${_case}
                     MpiSweep.test_${_case})
    # Open MPI keeps some allocations until exit on purpose: no leak report for it.
    set_tests_properties(sweep_mpi_${_case} PROPERTIES
      TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL ON
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;OMPI_MCA_btl=self,vader;OMPI_MCA_oob_tcp_if_include=lo;OMPI_MCA_btl_tcp_if_include=lo")
  endforeach()
else()
  message(STATUS "telos: the sweep's mpirun tests are off (MPI not found)")
endif()
