cmake_minimum_required(VERSION 3.25)
project(telos VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TELOS_BUILD_TESTS "Build the test suite" ON)
option(TELOS_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
# The Python module `telos` (python/, docs/library.md). Off in the asan and fuzz presets: a
# sanitized extension module would need libasan preloaded into the Python interpreter.
option(TELOS_BUILD_PYTHON "Build the Python module (pybind11)" ON)

# Unity builds: each target's sources compile in batches of up to 8 files per translation unit,
# so the heavy headers (Eigen, FCL, GoogleTest, RapidCheck) are parsed and their templates
# instantiated once per batch instead of once per file: about half the CPU time of a clean
# build. -DTELOS_UNITY_BUILD=OFF compiles file by file (e.g. to check a file's own includes).
option(TELOS_UNITY_BUILD "Compile each target's sources in batches (unity build)" ON)
set(CMAKE_UNITY_BUILD ${TELOS_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

find_program(TELOS_CCACHE ccache)
if(TELOS_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${TELOS_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(TelosDependencies)
include(TelosHelpers)

add_subdirectory(core)
add_subdirectory(models)
add_subdirectory(planners)
add_subdirectory(hardware)
add_subdirectory(scenarios)
add_subdirectory(tools)
if(TELOS_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(TelosPackage)

if(TELOS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TELOS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
