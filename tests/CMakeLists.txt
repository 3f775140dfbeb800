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
# The source tree stands alone too: its comments cite the repository's docs, never a file outside
# it or a machine path; and the lint fails, naming file:line, on each kind planted in small trees.
add_test(NAME lint.sources_stand_alone
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint_docs.sh --sources ${PROJECT_SOURCE_DIR})
add_test(NAME lint.sources_stand_alone_self_check
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lint_docs_test.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/lint_docs.sh)
set_tests_properties(lint.sources_stand_alone_self_check PROPERTIES
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 120)
# README.md and docs/ stand alone: no references to files outside the repository, no machine paths.
add_test(NAME lint.docs_stand_alone
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint_docs.sh ${PROJECT_SOURCE_DIR})
# The lint catches what it is meant to (planted in a tree of its own); LICENSE is BSD-3-Clause;
# CITATION.cff, README.md and docs/model.md cite the paper alike; the README documents every
# trace column.
add_test(NAME docs.licence_citation_and_lint
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:telos>)
set_tests_properties(docs.licence_citation_and_lint PROPERTIES
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 120)

# The libraries' layering: CMake's DEPS, docs/design.md's dependency table and every telos
# include agree, with no cycle, no library reaching into tools/ and no OPTIONAL include; and the
# checker itself on small trees with one fault each.
add_test(NAME lint.layering
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lint_layering.py ${PROJECT_SOURCE_DIR})
add_test(NAME lint.layering_self_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lint_layering.py --self-test)
