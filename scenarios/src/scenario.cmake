target_sources(telos_scenarios PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/hil_trial.cpp
  ${CMAKE_CURRENT_LIST_DIR}/measured_arm_plant.cpp
  ${CMAKE_CURRENT_LIST_DIR}/motion_guard.cpp
  ${CMAKE_CURRENT_LIST_DIR}/move_to_start.cpp
  ${CMAKE_CURRENT_LIST_DIR}/realism_report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/realism_statistics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reference_planning.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scenario.cpp
  ${CMAKE_CURRENT_LIST_DIR}/simulated_plant.cpp
  ${CMAKE_CURRENT_LIST_DIR}/simulation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trial_monitor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trial_runner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trial_status.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trial_summary.cpp
)
target_link_libraries(telos_scenarios PUBLIC nlohmann_json::nlohmann_json)
# make_trial_runner stays an object of its own in the archive: a test tool links its own
# make_trial_runner (tests/scenarios/sweep/toy_make_trial_runner.cpp) in its place, which works
# only if no other symbol the tool needs pulls in this one's object.
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/trial_runner.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
