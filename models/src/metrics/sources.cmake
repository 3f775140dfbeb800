target_sources(telos_models PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/estimator_metrics.cpp
)
