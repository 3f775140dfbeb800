# The installable package: `cmake --install` into a fresh prefix, then a program outside the
# build finds it with find_package(telos) and runs one trial and five inference steps.
add_test(NAME install.find_package_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work
                 "${CMAKE_CXX_COMPILER}" "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
# Installing needs every installed target built; the consumer compiles one file, with this
# build's compiler and flags (so that it links the sanitized libraries of the asan preset).
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 300 RUN_SERIAL ON)
