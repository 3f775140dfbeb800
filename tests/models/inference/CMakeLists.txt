telos_test(telos_models_inference_tests
  SOURCES
    adaptive_rbii_estimator_test.cpp
    angle_window_test.cpp
    beta_fit_test.cpp
    estimator_bank_test.cpp
    inference_config_test.cpp
    rbii_update_property_test.cpp
    switch_rate_test.cpp
    teleop_log_test.cpp
    parameter_fit_test.cpp
    progress_source_test.cpp
    worked_examples_test.cpp
  DEPS telos::models
)
# Its own binary: support/counting_new.cpp replaces the global operator new to count
# allocations.
telos_test(telos_models_inference_allocation_tests
  SOURCES bank_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_new.cpp
  DEPS telos::models
)
# `telos infer` / `telos fit-beta` end to end, on the built binary.
telos_test(telos_infer_cli_tests SOURCES infer_cli_test.cpp DEPS)
target_compile_definitions(telos_infer_cli_tests PRIVATE TELOS_BINARY="$<TARGET_FILE:telos>")
add_dependencies(telos_infer_cli_tests telos)
