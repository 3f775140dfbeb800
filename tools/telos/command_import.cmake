target_sources(telos PRIVATE ${CMAKE_CURRENT_LIST_DIR}/command_import.cpp)
# `telos import rosbag` needs the ROS bridge built with rosbag (hardware/ros); without it the
# command says so.
if(TARGET telos_hardware_ros)
  target_link_libraries(telos PRIVATE telos::hardware_ros)
endif()
