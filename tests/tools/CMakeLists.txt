# Tests of the telos command-line tool, run against the real binary.
add_test(NAME cli.run_and_validate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_test.sh $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run_and_validate PROPERTIES TIMEOUT 300)
add_test(NAME cli.sweep_real_scenario
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.sh $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.sweep_real_scenario PROPERTIES TIMEOUT 300)
add_test(NAME cli.hil
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_cli_test.sh $<TARGET_FILE:telos>
                 $<TARGET_FILE:telos-fake-arm> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.study_small
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study_cli_test.sh $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.study_small PROPERTIES TIMEOUT 1200)
add_test(NAME cli.replay_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay_browser_test.sh $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:telos-fake-arm>)
set_tests_properties(cli.replay_browser PROPERTIES TIMEOUT 900)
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
add_test(NAME cli.fuzz
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_fuzz_test.py
                 $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.fuzz PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 900)
# SIGINT / SIGTERM to telos sweep and telos study: whole trials stored, exit 130 / 143, resumable.
add_test(NAME cli.signals
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/signal_cli_test.py
                 $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.signals PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 600)
