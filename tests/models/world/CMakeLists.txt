telos_test(telos_models_world_tests
  SOURCES
    collision_world_test.cpp
    scene_test.cpp
  DEPS telos::models Threads::Threads
)
# Its own binary: it replaces the global operator new to count allocations.
telos_test(telos_models_world_allocation_tests SOURCES collision_allocation_test.cpp
           DEPS telos::models)
