# The ROS 1 bridge against real ROS nodes on a real master (127.0.0.1). tools/test.sh and .ci/run
# start a roscore and export ROS_MASTER_URI; without a reachable master these tests FAIL, saying
# so (they do not skip).
if(NOT TELOS_HAVE_ROS)
  return()
endif()

# The stand-in kinova-ros driver and the /joy replayer: real child processes.
if(NOT TARGET telos-fake-kinova-driver)
  add_executable(telos-fake-kinova-driver fake_kinova_driver.cpp)
  target_link_libraries(telos-fake-kinova-driver PRIVATE telos::kinova_msgs telos::hardware_ros
                                                         CLI11::CLI11 nlohmann_json::nlohmann_json)
  telos_warnings(telos-fake-kinova-driver)
endif()
add_executable(telos-joy-replay joy_replay.cpp)
target_link_libraries(telos-joy-replay PRIVATE telos::hardware_ros telos_ros_deps CLI11::CLI11)
telos_warnings(telos-joy-replay)

# Without a master: units, md5 sums, mapping files.
telos_test(telos_hardware_ros_unit_tests
  SOURCES kinova_units_test.cpp joy_mapping_test.cpp message_md5_test.cpp
          ros_robot_link_url_test.cpp
  DEPS telos::hardware_ros telos::kinova_msgs
)

# telos import rosbag (no master needed): a bag written with the real rosbag API, imported and
# checked against forward kinematics computed in the test (needs python3-rosbag).
add_test(NAME ros.import_rosbag
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/rosbag_import_test.py
                 $<TARGET_FILE:telos> ${PROJECT_SOURCE_DIR})
set_tests_properties(ros.import_rosbag PROPERTIES TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# With the master: the link and the /joy input against real nodes (each test a few seconds).
telos_test(telos_hardware_ros_graph_tests
  SOURCES ros_link_test.cpp
  DEPS telos::hardware_ros telos::kinova_msgs
)
target_compile_definitions(telos_hardware_ros_graph_tests PRIVATE
  TELOS_FAKE_KINOVA_DRIVER="$<TARGET_FILE:telos-fake-kinova-driver>"
  TELOS_JOY_REPLAY="$<TARGET_FILE:telos-joy-replay>")
target_link_libraries(telos_hardware_ros_graph_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(telos_hardware_ros_graph_tests telos-fake-kinova-driver telos-joy-replay)
# With the master: the /joy input through the InputDevice conformance suite (one test a second).
telos_test(telos_hardware_ros_joy_conformance_tests
  SOURCES ros_joy_conformance_test.cpp
  DEPS telos::hardware_ros telos_ros_deps
)

# telos hil --robot ros:… end to end (scripts; bounded; they kill their children by PID).
foreach(case match silent dead master joy bad)
  add_test(NAME ros.hil_cli.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros_hil_cli_test.sh ${case} $<TARGET_FILE:telos>
                   $<TARGET_FILE:telos-fake-kinova-driver> $<TARGET_FILE:telos-joy-replay>
                   ${PROJECT_SOURCE_DIR})
  # Paced in real time: alone, so other tests cannot make them lose ticks.
  set_tests_properties(ros.hil_cli.${case} PROPERTIES TIMEOUT 90 RUN_SERIAL ON)
endforeach()
