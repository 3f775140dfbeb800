telos_test(telos_operator_tests
  SOURCES
    operator_task_test.cpp
  DEPS telos::models
)
