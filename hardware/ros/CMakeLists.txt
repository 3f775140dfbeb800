# telos::hardware_ros — the ROS 1 bridge: a robot link speaking the kinova-ros driver's topics
# and a /joy input device (docs/ros.md). Only files in this folder see roscpp.

# kinova_msgs: C++ headers generated at build time from our copies of kinova-ros's .msg files
# (identical definitions, so identical md5 sums: the driver accepts the connection).
set(telos_kinova_msgs PoseVelocity JointVelocity FingerPosition)
set(telos_msg_dir ${CMAKE_CURRENT_SOURCE_DIR}/msg/kinova_msgs)
set(telos_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(telos_gen_headers)
foreach(msg ${telos_kinova_msgs})
  set(out ${telos_gen_dir}/kinova_msgs/${msg}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${TELOS_ROS_PYTHON} ${TELOS_GENCPP} ${telos_msg_dir}/${msg}.msg
            -Ikinova_msgs:${telos_msg_dir} -p kinova_msgs -o ${telos_gen_dir}/kinova_msgs
            -e ${TELOS_GENCPP_TEMPLATES}
    DEPENDS ${telos_msg_dir}/${msg}.msg ${TELOS_GENCPP}
    COMMENT "Generating kinova_msgs/${msg}.h"
    VERBATIM)
  list(APPEND telos_gen_headers ${out})
endforeach()
add_custom_target(telos_kinova_msgs_gen DEPENDS ${telos_gen_headers})
# The generated headers, for the library and the test nodes that speak the driver's topics.
add_library(telos_kinova_msgs INTERFACE)
add_dependencies(telos_kinova_msgs telos_kinova_msgs_gen)
target_include_directories(telos_kinova_msgs SYSTEM INTERFACE ${telos_gen_dir})
target_link_libraries(telos_kinova_msgs INTERFACE telos_ros_deps)
add_library(telos::kinova_msgs ALIAS telos_kinova_msgs)

# Not installed: its message headers are generated into the build tree, and programs outside
# the build reach the ROS bridge through the installed `telos hil` tool.
telos_library(hardware_ros NO_INSTALL
  SOURCES
    src/joy_mapping.cpp
    src/kinova_units.cpp
    src/ros_joy_input.cpp
    src/ros_node.cpp
    src/ros_rig_backend.cpp
    src/ros_robot_link.cpp
  DEPS
    telos::hardware
    telos::core
)
target_link_libraries(telos_hardware_ros PRIVATE telos::kinova_msgs nlohmann_json::nlohmann_json)
add_dependencies(telos_hardware_ros telos_kinova_msgs_gen)

# The rosbag importer (`telos import rosbag`, docs/your-data.md). It reads bags through Debian's
# python3-rosbag in a child process (scripts/rosbag_messages.py): the C++ librosbag of Debian 12
# includes pluginlib headers of ROS 2 (ament) that do not build against ROS 1.
target_sources(telos_hardware_ros PRIVATE src/rosbag_import.cpp)
set_source_files_properties(src/rosbag_import.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
  COMPILE_DEFINITIONS
  "TELOS_ROSBAG_PYTHON=\"${TELOS_ROS_PYTHON}\";TELOS_ROSBAG_MESSAGES=\"${CMAKE_CURRENT_SOURCE_DIR}/scripts/rosbag_messages.py\"")
execute_process(COMMAND ${TELOS_ROS_PYTHON} -c "import rosbag" RESULT_VARIABLE _telos_rosbag_rc
                OUTPUT_QUIET ERROR_QUIET)
if(_telos_rosbag_rc EQUAL 0)
  message(STATUS "telos: rosbag import: built (python3-rosbag found)")
else()
  message(STATUS "telos: rosbag import: built, but python3-rosbag is missing: it will say so")
endif()
