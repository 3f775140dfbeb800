target_sources(telos_models PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/control_mode.cpp
  ${CMAKE_CURRENT_LIST_DIR}/control_interface.cpp
  ${CMAKE_CURRENT_LIST_DIR}/intent_schedule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joystick_interface.cpp
  ${CMAKE_CURRENT_LIST_DIR}/log_operator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/operator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/operator_params.cpp
  ${CMAKE_CURRENT_LIST_DIR}/operator_reference.cpp
  ${CMAKE_CURRENT_LIST_DIR}/task_tolerance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/simulated_operator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sip_n_puff_interface.cpp
  ${CMAKE_CURRENT_LIST_DIR}/straight_line_reference.cpp
  ${CMAKE_CURRENT_LIST_DIR}/teleop_step.cpp
)
