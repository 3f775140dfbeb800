# The installable package: `cmake --install` into a fresh prefix, then a program outside the
# build finds it with find_package(telos) and runs one trial and one inference step.
add_test(NAME install.find_package_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
# Installing needs every installed target built; the consumer compiles one file.
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 300 RUN_SERIAL ON)
