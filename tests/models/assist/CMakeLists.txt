telos_test(telos_models_assist_tests
  SOURCES
    blending_test.cpp
    potential_field_test.cpp
  DEPS telos::models
)
