target_sources(telos PRIVATE ${CMAKE_CURRENT_LIST_DIR}/command_hil.cpp)
# The ROS 1 robot link and /joy input, when the ROS bridge is built (docs/ros.md).
if(TARGET telos_hardware_ros)
  target_link_libraries(telos PRIVATE telos::hardware_ros)
  target_compile_definitions(telos PRIVATE TELOS_HAVE_ROS=1)
else()
  target_compile_definitions(telos PRIVATE TELOS_HAVE_ROS=0)
endif()
