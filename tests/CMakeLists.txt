include(GoogleTest)

# No test reads or writes the user's plan cache: the GoogleTest binaries get one under the build
# folder (telos_test), and tools/test.sh sets it for every other test.
set(TELOS_TEST_PLAN_CACHE ${CMAKE_BINARY_DIR}/test-plan-cache)

# One test binary per area; each area's list lives beside its tests.
add_subdirectory(core)
foreach(area models/robot models/world models/operator models/inference models/assist
             models/metrics planners hardware hardware/ros scenarios tools install python)
  add_subdirectory(${area})
endforeach()

# No global, implementation-defined or clock-seeded randomness anywhere in our sources.
add_test(NAME lint.no_global_randomness
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint_randomness.sh ${PROJECT_SOURCE_DIR})
# README.md and docs/ stand alone: no references to files outside the repository, no machine paths.
add_test(NAME lint.docs_stand_alone
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint_docs.sh ${PROJECT_SOURCE_DIR})

