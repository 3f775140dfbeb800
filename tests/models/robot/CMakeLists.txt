telos_test(telos_models_robot_tests
  SOURCES
    joint_limits_test.cpp
    link_frames_sharing_test.cpp
    mico_kinematics_test.cpp
    mico_link_shapes_test.cpp
    resolved_rate_controller_test.cpp
  DEPS telos::models
)
# Its own binary: support/counting_new.cpp replaces the global operator new to count
# allocations.
telos_test(telos_models_robot_allocation_tests
  SOURCES resolved_rate_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_new.cpp
  DEPS telos::models
)
