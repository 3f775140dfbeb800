target_sources(telos PRIVATE ${CMAKE_CURRENT_LIST_DIR}/command_import.cpp)
# `telos import rosbag` runs in telos-ros (command_hil.cmake), which links the ROS bridge;
# `telos` hands the command over to it.
