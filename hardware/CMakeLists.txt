# telos::hardware — the bridge to real time: pacer, robot-link protocol and transports, the
# driver-side safety core used by telos-fake-arm, and input devices.
telos_library(hardware
  SOURCES
    src/arm_driver.cpp
    src/arm_limits.cpp
    src/bridge.cpp
    src/crc32.cpp
    src/device_operator.cpp
    src/evdev_input.cpp
    src/evdev_mapping.cpp
    src/fault_injector.cpp
    src/hil_rig.cpp
    src/hil_loop.cpp
    src/hil_status_line.cpp
    src/lateness_histogram.cpp
    src/mapping_line.cpp
    src/mico_plant.cpp
    src/pacer.cpp
    src/protocol.cpp
    src/realtime.cpp
    src/recorded_input.cpp
    src/state_check.cpp
    src/udp_robot_link.cpp
    src/wall_clock.cpp
  DEPS
    telos::core
    telos::models
)
target_link_libraries(telos_hardware PRIVATE nlohmann_json::nlohmann_json)

# The ROS 1 bridge (docs/ros.md): only when the ROS packages were found.
if(TELOS_HAVE_ROS)
  add_subdirectory(ros)
  message(STATUS "telos: ROS 1 bridge: built (roscpp ${TELOS_ROS_roscpp_VERSION})")
else()
  message(STATUS "telos: ROS 1 bridge: not built (roscpp, sensor_msgs or gencpp not found)")
endif()
