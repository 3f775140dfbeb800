telos_test(telos_core_tests
  SOURCES
    boltzmann_direction_test.cpp
    clock_test.cpp
    csv_trace_writer_test.cpp
    format_double_test.cpp
    input_error_test.cpp
    input_file_test.cpp
    kernel_test.cpp
    output_set_test.cpp
    random_stream_test.cpp
    rate_test.cpp
    stop_signal_test.cpp
  DEPS telos::core
)
# Its own binary: support/counting_new.cpp replaces the global operator new to count
# allocations.
telos_test(telos_core_allocation_tests
  SOURCES kernel_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_new.cpp
  DEPS telos::core
)
