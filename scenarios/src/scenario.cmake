target_sources(telos_scenarios PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/reference_planning.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scenario.cpp
  ${CMAKE_CURRENT_LIST_DIR}/simulation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trial_runner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trial_summary.cpp
)
target_link_libraries(telos_scenarios PUBLIC nlohmann_json::nlohmann_json)
