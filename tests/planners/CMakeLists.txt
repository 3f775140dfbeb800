add_executable(telos_plan_probe plan_probe.cpp)
target_link_libraries(telos_plan_probe PRIVATE telos::planners)
target_include_directories(telos_plan_probe PRIVATE ${PROJECT_SOURCE_DIR}/tests)
telos_warnings(telos_plan_probe)

telos_test(telos_planners_tests
  SOURCES
    inverse_kinematics_test.cpp
    plan_cache_test.cpp
    planner_module_test.cpp
    plan_store_test.cpp
    reference_planner_test.cpp
    reference_trajectory_test.cpp
  DEPS telos::planners Threads::Threads
)
target_compile_definitions(telos_planners_tests
                           PRIVATE TELOS_PLAN_PROBE="$<TARGET_FILE:telos_plan_probe>")
add_dependencies(telos_planners_tests telos_plan_probe)
