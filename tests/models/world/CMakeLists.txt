telos_test(telos_models_world_tests
  SOURCES
    collision_bounds_test.cpp
    collision_world_test.cpp
    scene_test.cpp
    scene_shapes_test.cpp
  DEPS telos::models Threads::Threads
)
# Its own binary: support/counting_new.cpp replaces the global operator new to count
# allocations.
telos_test(telos_models_world_allocation_tests
  SOURCES collision_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_new.cpp
  DEPS telos::models
)
# Its own binary: it sees the collision module loaded only by the exact answers it asks for.
telos_test(telos_models_world_module_tests
  SOURCES collision_module_test.cpp
  DEPS telos::models
)
