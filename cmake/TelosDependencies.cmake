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

# yaml-cpp and SQLite from their static archives (Debian ships both, position-independent): two
# shared objects fewer for the dynamic loader to map and relocate at every start of a program
# (about 1,700 symbol relocations and a tenth of the loader's instructions for `telos`,
# docs/performance.md). SQLite's archive needs libm, libdl and pthreads. Programs outside the
# build that link the installed libraries get whatever their own find_package finds.
option(TELOS_STATIC_YAML_SQLITE "Link yaml-cpp and SQLite from their static archives" ON)
if(TELOS_STATIC_YAML_SQLITE)
  find_library(TELOS_YAML_CPP_ARCHIVE libyaml-cpp.a)
  find_library(TELOS_SQLITE3_ARCHIVE libsqlite3.a)
  if(TELOS_YAML_CPP_ARCHIVE AND TELOS_SQLITE3_ARCHIVE)
    get_target_property(_telos_yaml_configs yaml-cpp IMPORTED_CONFIGURATIONS)
    foreach(config IN LISTS _telos_yaml_configs)
      set_property(TARGET yaml-cpp PROPERTY IMPORTED_LOCATION_${config} ${TELOS_YAML_CPP_ARCHIVE})
    endforeach()
    set_property(TARGET yaml-cpp PROPERTY IMPORTED_LOCATION ${TELOS_YAML_CPP_ARCHIVE})
    set_property(TARGET SQLite::SQLite3 PROPERTY IMPORTED_LOCATION ${TELOS_SQLITE3_ARCHIVE})
    set_property(TARGET SQLite::SQLite3 APPEND PROPERTY INTERFACE_LINK_LIBRARIES
                 m ${CMAKE_DL_LIBS} Threads::Threads)
  endif()
endif()

# OMPL ships no imported target: wrap it, with SYSTEM includes (its headers trip -Wpedantic).
if(NOT TARGET telos_ompl)
  add_library(telos_ompl INTERFACE)
  target_include_directories(telos_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(telos_ompl INTERFACE ${OMPL_LIBRARIES} Boost::serialization
                                             Boost::filesystem Boost::system)
  add_library(telos::ompl ALIAS telos_ompl)
  # Only the planner module (planners/CMakeLists.txt) links it: not exported, and programs that
  # link the installed libraries need no OMPL.
endif()

if(TELOS_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)
  find_package(rapidcheck REQUIRED)
endif()
if(TELOS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# ROS 1 (optional): the ROS bridge (hardware/ros) builds only when Debian's roscpp and
# sensor_msgs are found (pkg-config) together with gencpp and a Python 3 that imports genmsg
# (Debian's /usr/bin/python3; another python3 first on PATH would not see them).
option(TELOS_WITH_ROS "Build the ROS 1 bridge when the ROS packages are found" ON)
set(TELOS_HAVE_ROS OFF)
if(TELOS_WITH_ROS)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(TELOS_ROS QUIET IMPORTED_TARGET roscpp sensor_msgs std_msgs)
  endif()
  find_program(TELOS_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_file(TELOS_GENCPP gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
  find_path(TELOS_GENCPP_TEMPLATES msg.h.template PATHS /usr/share/gencpp NO_DEFAULT_PATH)
  set(_telos_genmsg_ok FALSE)
  if(TELOS_ROS_PYTHON)
    execute_process(COMMAND ${TELOS_ROS_PYTHON} -c "import genmsg, gencpp"
                    RESULT_VARIABLE _telos_genmsg_rc OUTPUT_QUIET ERROR_QUIET)
    if(_telos_genmsg_rc EQUAL 0)
      set(_telos_genmsg_ok TRUE)
    endif()
  endif()
  if(TELOS_ROS_FOUND AND TELOS_GENCPP AND TELOS_GENCPP_TEMPLATES AND _telos_genmsg_ok)
    set(TELOS_HAVE_ROS ON)
    if(NOT TARGET telos_ros_deps)
      # roscpp and the message headers, SYSTEM so that their warnings never fail our build.
      add_library(telos_ros_deps INTERFACE)
      target_include_directories(telos_ros_deps SYSTEM INTERFACE ${TELOS_ROS_INCLUDE_DIRS})
      target_link_libraries(telos_ros_deps INTERFACE PkgConfig::TELOS_ROS)
    endif()
    find_program(TELOS_ROSCORE roscore)
  endif()
endif()
