# The Monte Carlo sweep engine: grid, trial seeds, SQLite results, thread pool, summary.
target_sources(telos_scenarios PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/results_database.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_progress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_runner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_spec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_summary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/thread_pool.cpp
)
target_link_libraries(telos_scenarios PUBLIC SQLite::SQLite3 Threads::Threads)
target_link_libraries(telos_scenarios PRIVATE nlohmann_json::nlohmann_json)
