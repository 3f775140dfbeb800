telos_test(telos_operator_tests
  SOURCES
    beta_recovery_test.cpp
    intent_schedule_test.cpp
    joystick_interface_test.cpp
    device_log_operator_test.cpp
    device_log_test.cpp
    operator_model_test.cpp
    operator_conformance_test.cpp
    operator_params_test.cpp
    operator_task_test.cpp
    simulated_operator_test.cpp
    sip_n_puff_interface_test.cpp
    straight_line_reference_test.cpp
  DEPS telos::models
)
# Its own binary: support/counting_new.cpp replaces the global operator new to count
# allocations.
telos_test(telos_operator_allocation_tests
  SOURCES operator_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_new.cpp
  DEPS telos::models
)
