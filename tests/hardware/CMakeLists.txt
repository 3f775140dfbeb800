telos_test(telos_hardware_tests
  SOURCES
    arm_driver_test.cpp
    arm_limits_test.cpp
    fault_injector_test.cpp
    hil_loop_test.cpp
    lateness_histogram_test.cpp
    packet_receiver_test.cpp
    pacer_test.cpp
    protocol_test.cpp
  DEPS telos::hardware nlohmann_json::nlohmann_json
)
