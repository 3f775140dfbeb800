# A program outside the telos build that finds an installed telos with find_package and runs one
# trial and one inference step (tests/install/install_test.sh builds it against a fresh prefix).
cmake_minimum_required(VERSION 3.25)
project(telos_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(telos 0.1 REQUIRED)
if(NOT EXISTS ${telos_SCENARIO_DIR}/paper/task1-joystick.yaml)
  message(FATAL_ERROR "telos_SCENARIO_DIR (${telos_SCENARIO_DIR}) holds no paper scenarios")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE telos::telos)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
