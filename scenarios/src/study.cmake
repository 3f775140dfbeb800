# `telos study`: the paper's protocol with simulated subjects (docs/study.md).
target_sources(telos_scenarios PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/study_plan.cpp
  ${CMAKE_CURRENT_LIST_DIR}/study_robustness.cpp
  ${CMAKE_CURRENT_LIST_DIR}/study_runner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/study_spec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/study_tables.cpp
  ${CMAKE_CURRENT_LIST_DIR}/subject_population.cpp
)
