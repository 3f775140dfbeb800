# Pacer tick lateness at 100 Hz (idle and with the other core loaded) and the protocol's costs.
#   build/release/bench/hardware_bench --duration_s=60
telos_benchmark(hardware_bench SOURCES hardware_bench.cpp DEPS telos::hardware Threads::Threads)

# Command-to-state round trip through a ROS master on loopback at 100 Hz (needs a roscore and
# ROS_MASTER_URI; docs/ros.md):
#   build/release/bench/ros_roundtrip_bench --duration 60
if(TELOS_HAVE_ROS)
  if(NOT TARGET telos-fake-kinova-driver)
    add_executable(telos-fake-kinova-driver
                   ${PROJECT_SOURCE_DIR}/tests/hardware/ros/fake_kinova_driver.cpp)
    target_link_libraries(telos-fake-kinova-driver
                          PRIVATE telos::kinova_msgs telos::hardware_ros CLI11::CLI11
                                  nlohmann_json::nlohmann_json)
    telos_warnings(telos-fake-kinova-driver)
  endif()
  add_executable(ros_roundtrip_bench ros_roundtrip_bench.cpp)
  target_link_libraries(ros_roundtrip_bench PRIVATE telos::hardware_ros telos::kinova_msgs
                                                    telos::hardware CLI11::CLI11)
  target_include_directories(ros_roundtrip_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(ros_roundtrip_bench PRIVATE
    TELOS_FAKE_KINOVA_DRIVER="$<TARGET_FILE:telos-fake-kinova-driver>")
  add_dependencies(ros_roundtrip_bench telos-fake-kinova-driver)
  telos_warnings(ros_roundtrip_bench)
endif()
