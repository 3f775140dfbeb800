# Tests of the telos command-line tool, run against the real binary.
add_test(NAME cli.run_and_validate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_test.sh $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run_and_validate PROPERTIES TIMEOUT 300)
add_test(NAME cli.sweep_real_scenario
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.sh $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.sweep_real_scenario PROPERTIES TIMEOUT 300)
# The on-disk plan cache: cold and warm runs give the same trace; stale and corrupt files unused.
# tools/run-default.sh builds the telos tool alone: no test, no benchmark (asked of ninja).
add_test(NAME cli.default_build_only_telos
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/default_build_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR} ${CMAKE_MAKE_PROGRAM})
set_tests_properties(cli.default_build_only_telos PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
add_test(NAME cli.plan_cache
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plan_cache_cli_test.sh $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.plan_cache PROPERTIES TIMEOUT 120)
# The tool loads no Open MPI (ldd); MPI sweeps run in telos-mpi-sweep, to which `telos sweep`
# hands over under mpirun (docs/distributed.md).
set(_telos_mpi_libraries "libmpi[._]|libopen-rte|libopen-pal")
if(TARGET telos-mpi-sweep)
  add_test(NAME cli.no_mpi_in_main_binary
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_library_in_binary_test.sh "Open MPI"
                   ${_telos_mpi_libraries} $<TARGET_FILE:telos> $<TARGET_FILE:telos-mpi-sweep>)
  find_package(MPI COMPONENTS CXX QUIET)
  set(_telos_sanitized 0)
  if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
    set(_telos_sanitized 1)
  endif()
  add_test(NAME cli.sweep_under_mpirun
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_mpirun_test.py
                   $<TARGET_FILE:telos> ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep_under_mpirun)
  set_tests_properties(cli.sweep_under_mpirun PROPERTIES
    TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL ON
    ENVIRONMENT "TELOS_SANITIZED=${_telos_sanitized};ASAN_OPTIONS=detect_leaks=0;OMPI_MCA_btl=self,vader;OMPI_MCA_oob_tcp_if_include=lo;OMPI_MCA_btl_tcp_if_include=lo")
else()
  add_test(NAME cli.no_mpi_in_main_binary
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_library_in_binary_test.sh "Open MPI"
                   ${_telos_mpi_libraries} $<TARGET_FILE:telos>)
endif()
# Nor any ROS 1 library (nor Open MPI): a ROS robot or input runs in telos-ros, to which `telos
# hil` hands over (docs/ros.md); where it was built, the same check must find ROS there.
set(_telos_ros_libraries "libros|roscpp|librosconsole|librostime|libxmlrpcpp|libcpp_common")
if(TARGET telos-ros)
  add_test(NAME cli.no_ros_in_main_binary
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_library_in_binary_test.sh "ROS 1 or Open MPI"
                   "${_telos_ros_libraries}|${_telos_mpi_libraries}" $<TARGET_FILE:telos>
                   $<TARGET_FILE:telos-ros>)
else()
  add_test(NAME cli.no_ros_in_main_binary
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_library_in_binary_test.sh "ROS 1 or Open MPI"
                   "${_telos_ros_libraries}|${_telos_mpi_libraries}" $<TARGET_FILE:telos>)
endif()
# Nor OMPL, ODE or the Boost libraries OMPL needs: the planner module holds them and is loaded
# only when a plan is computed (docs/robot.md); the module itself must show them. The second
# test runs the binary: cached plans map none of them, a missing module is a one-line error.
set(_telos_ompl_libraries "libompl|libode|libboost_(serialization|filesystem|system)")
set(_telos_ompl_check ${CMAKE_CURRENT_SOURCE_DIR}/no_library_in_binary_test.sh)
add_test(NAME cli.no_ompl_in_main_binary
         COMMAND ${_telos_ompl_check} "OMPL" "${_telos_ompl_libraries}" $<TARGET_FILE:telos>
                 $<TARGET_FILE:telos_ompl_planner>)
if(TARGET telos-mpi-sweep)
  add_test(NAME cli.no_ompl_in_mpi_sweep_binary
           COMMAND ${_telos_ompl_check} "OMPL" "${_telos_ompl_libraries}"
                   $<TARGET_FILE:telos-mpi-sweep> $<TARGET_FILE:telos_ompl_planner>)
endif()
add_test(NAME cli.planner_module
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/planner_module_cli_test.sh $<TARGET_FILE:telos>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.planner_module PROPERTIES TIMEOUT 120)
# Nor FCL with libccd and octomap: the collision module holds them (docs/robot.md); the module
# itself must show them. The second test runs the binary: validate never maps them, a run does.
set(_telos_fcl_libraries "libfcl|libccd|liboctomap|liboctomath")
add_test(NAME cli.no_fcl_in_main_binary
         COMMAND ${_telos_ompl_check} "FCL" "${_telos_fcl_libraries}" $<TARGET_FILE:telos>
                 $<TARGET_FILE:telos_collision_fcl>)
add_test(NAME cli.collision_module
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/collision_module_cli_test.sh $<TARGET_FILE:telos>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.collision_module PROPERTIES TIMEOUT 120)
if(TARGET telos-mpi-sweep)
  add_test(NAME cli.no_fcl_in_mpi_sweep_binary
           COMMAND ${_telos_ompl_check} "FCL" "${_telos_fcl_libraries}"
                   $<TARGET_FILE:telos-mpi-sweep> $<TARGET_FILE:telos_collision_fcl>)
endif()
add_test(NAME cli.input_and_output_files
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/files_cli_test.sh $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.input_and_output_files PROPERTIES TIMEOUT 300)
add_test(NAME cli.hil
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_cli_test.sh $<TARGET_FILE:telos>
                 $<TARGET_FILE:telos-fake-arm> ${PROJECT_SOURCE_DIR})
# On a terminal (a pseudo-terminal): one status line rewritten ten times per second.
add_test(NAME cli.hil_live_status
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hil_live_status_test.py
                 $<TARGET_FILE:telos> $<TARGET_FILE:telos-fake-arm> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.hil_live_status PROPERTIES RUN_SERIAL ON ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1"
                                                    TIMEOUT 60)
add_test(NAME cli.hil_move_and_guard
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_start_test.sh $<TARGET_FILE:telos>
                 $<TARGET_FILE:telos-fake-arm> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.hil_signals
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_signal_test.sh $<TARGET_FILE:telos>
                 $<TARGET_FILE:telos-fake-arm> ${PROJECT_SOURCE_DIR})
# Paced in real time against a 100 Hz arm: alone, so the other tests' load cannot make them lose
# ticks (which they then report, correctly, as faults).
set_tests_properties(cli.hil cli.hil_move_and_guard cli.hil_signals PROPERTIES RUN_SERIAL ON)
add_test(NAME cli.study_small
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study_cli_test.sh $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.study_small PROPERTIES TIMEOUT 1200)
add_test(NAME cli.replay_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay_browser_test.sh $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:telos-fake-arm>)
set_tests_properties(cli.replay_browser PROPERTIES TIMEOUT 900)
# A stored study trial replayed with --set: a what-if whose --set wins, naming what it replaced.
add_test(NAME cli.replay_what_if
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay_what_if_test.sh $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.replay_what_if PROPERTIES TIMEOUT 300)
# Every scenario key docs/scenario.md and docs/operator.md name is accepted, and every accepted
# key is documented (the loader is asked through telos validate).
add_test(NAME cli.scenario_keys_documented
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scenario_keys_doc_test.py
                 $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.scenario_keys_documented PROPERTIES TIMEOUT 120)
# The study report's statistics, claim logic and the shared plot style (Debian's Python).
add_test(NAME python.study_report
         COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/python
                 -p "test_*.py")
set_tests_properties(python.study_report PROPERTIES
                     ENVIRONMENT "MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 120)
# telos run, then telos infer on its trace: the same beliefs and metrics; both summaries plot.
add_test(NAME cli.infer_trace
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/infer_trace_test.py
                 $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.infer_trace PROPERTIES
                     ENVIRONMENT "MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 120)
# telos hil against the fake arm, then telos infer on its trace: the HIL run's own beliefs.
add_test(NAME cli.infer_hil_trace
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/infer_hil_trace_test.sh $<TARGET_FILE:telos>
                 $<TARGET_FILE:telos-fake-arm> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.infer_hil_trace PROPERTIES TIMEOUT 120)
# docs/your-data.md's worked example runs as written (a synthetic rosbag, needs python3-rosbag).
if(TARGET telos_hardware_ros)
  add_test(NAME cli.your_data_doc
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/your_data_doc_test.sh $<TARGET_FILE:telos>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.your_data_doc PROPERTIES TIMEOUT 120)
endif()
# One regression test per class of bad input (issue classes: aborts, validated-then-failing,
# silent wrong output, messages), against the real binary.
add_test(NAME cli.input_errors
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/input_errors_cli_test.py
                 $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.input_errors PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1"
                                                 TIMEOUT 300)
# A seeded, bounded fuzz pass over the command line: exit codes, one located line, no leftovers,
# and whatever validate accepts, run does.
# Fewer cases under the sanitizers, whose runs are several times slower.
set(_telos_fuzz_cases 1000)
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  set(_telos_fuzz_cases 250)
endif()
add_test(NAME cli.fuzz
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_fuzz_test.py
                 $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR} --cases ${_telos_fuzz_cases})
set_tests_properties(cli.fuzz PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 900)
# SIGINT / SIGTERM to telos sweep and telos study: whole trials stored, exit 130 / 143, resumable.
add_test(NAME cli.signals
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/signal_cli_test.py
                 $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.signals PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 600)
# telos run --device-log records a session; operator.model: device-log replays it tick for tick.
add_test(NAME cli.device_log_replay
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/device_log_replay_test.py
                 $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.device_log_replay PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1"
                                                      TIMEOUT 120)
# A trial process's heap on one transparent huge page (tools/telos/startup_heap.hpp), checked in
# a process of its own, whose heap at `main` is as fresh as the tool's.
add_executable(telos_startup_heap_check startup_heap_check.cpp
                                        ${PROJECT_SOURCE_DIR}/tools/telos/startup_heap.cpp)
target_include_directories(telos_startup_heap_check PRIVATE ${PROJECT_SOURCE_DIR}/tools)
telos_warnings(telos_startup_heap_check)
add_test(NAME cli.startup_heap_on_huge_page COMMAND telos_startup_heap_check)
set_tests_properties(cli.startup_heap_on_huge_page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 30)
