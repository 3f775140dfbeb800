target_sources(telos_models PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/action_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/amnesic_estimator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/annealing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/angle_window.cpp
  ${CMAKE_CURRENT_LIST_DIR}/belief.cpp
  ${CMAKE_CURRENT_LIST_DIR}/beta_fit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/estimator_bank.cpp
  ${CMAKE_CURRENT_LIST_DIR}/inference_config.cpp
  ${CMAKE_CURRENT_LIST_DIR}/log_space.cpp
  ${CMAKE_CURRENT_LIST_DIR}/memory_estimator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/parameter_fit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/proximity_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rbii_estimator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/step_features.cpp
  ${CMAKE_CURRENT_LIST_DIR}/teleop_log.cpp
  ${CMAKE_CURRENT_LIST_DIR}/transition.cpp
)
