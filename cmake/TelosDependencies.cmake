# Every third-party dependency, found from Debian's packages (see tools/setup.sh).
# Third-party include directories are SYSTEM so their warnings never fail our build.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS serialization filesystem system)
find_package(ompl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# OMPL ships no imported target: wrap it, with SYSTEM includes (its headers trip -Wpedantic).
if(NOT TARGET telos_ompl)
  add_library(telos_ompl INTERFACE)
  target_include_directories(telos_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(telos_ompl INTERFACE ${OMPL_LIBRARIES} Boost::serialization
                                             Boost::filesystem Boost::system)
  add_library(telos::ompl ALIAS telos_ompl)
endif()

if(TELOS_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)
  find_package(rapidcheck REQUIRED)
endif()
if(TELOS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
