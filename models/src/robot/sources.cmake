target_sources(telos_models PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/joint_limits.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mico_kinematics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mico_link_shapes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/resolved_rate_controller.cpp
)
