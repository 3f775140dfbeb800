telos_test(telos_hardware_tests
  SOURCES
    arm_driver_test.cpp
    arm_limits_test.cpp
    device_operator_test.cpp
    evdev_input_test.cpp
    fault_injector_test.cpp
    fuzz/packet_mutation_test.cpp
    hil_loop_test.cpp
    hil_rig_test.cpp
    hil_safety_test.cpp
    hil_status_line_test.cpp
    input_device_conformance_test.cpp
    lateness_histogram_test.cpp
    mico_plant_test.cpp
    packet_receiver_test.cpp
    pacer_test.cpp
    protocol_test.cpp
    realtime_test.cpp
    robot_link_conformance_test.cpp
  DEPS telos::hardware nlohmann_json::nlohmann_json
)

# Against telos-fake-arm as a child process on 127.0.0.1 (each test bounded to a few seconds).
telos_test(telos_hardware_fake_arm_tests
  SOURCES fake_arm_test.cpp
  DEPS telos::hardware nlohmann_json::nlohmann_json
)
target_compile_definitions(telos_hardware_fake_arm_tests
                           PRIVATE TELOS_FAKE_ARM="$<TARGET_FILE:telos-fake-arm>")
add_dependencies(telos_hardware_fake_arm_tests telos-fake-arm)

add_subdirectory(fuzz)

# Its own binary: support/counting_new.cpp replaces the global operator new to count
# allocations.
telos_test(telos_hardware_allocation_tests
  SOURCES hil_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_new.cpp
  DEPS telos::hardware
)
