telos_test(telos_models_world_tests
  SOURCES
    collision_world_test.cpp
    scene_test.cpp
  DEPS telos::models Threads::Threads
)
