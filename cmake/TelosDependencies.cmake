# Every third-party dependency, found from Debian's packages (see tools/setup.sh).
# Third-party include directories are SYSTEM so their warnings never fail our build.

# Programs link yaml-cpp and SQLite from their static archives: two shared objects fewer for the
# dynamic loader to map and relocate at every start (a tenth of the loader's instructions for
# `telos`, docs/performance.md). Debian's archives are not position-independent (-fPIE, not
# -fPIC), so shared objects (the Python module) keep the shared libraries: the two targets are
# defined here, before their packages' own, choosing by the type of what links them. SQLite's
# archive needs libm, libdl and pthreads. Programs outside the build that link the installed
# libraries get what their own find_package finds.
option(TELOS_STATIC_YAML_SQLITE "Programs link yaml-cpp and SQLite from their static archives" ON)
if(TELOS_STATIC_YAML_SQLITE AND NOT TARGET yaml-cpp AND NOT TARGET SQLite::SQLite3)
  find_library(TELOS_YAML_CPP_ARCHIVE libyaml-cpp.a)
  find_library(TELOS_YAML_CPP_SHARED yaml-cpp)
  find_path(TELOS_YAML_CPP_INCLUDE_DIR yaml-cpp/yaml.h)
  find_library(TELOS_SQLITE3_ARCHIVE libsqlite3.a)
  find_library(TELOS_SQLITE3_SHARED sqlite3)
  find_path(TELOS_SQLITE3_INCLUDE_DIR sqlite3.h)
  if(TELOS_YAML_CPP_ARCHIVE AND TELOS_YAML_CPP_SHARED AND TELOS_YAML_CPP_INCLUDE_DIR AND
     TELOS_SQLITE3_ARCHIVE AND TELOS_SQLITE3_SHARED AND TELOS_SQLITE3_INCLUDE_DIR)
    find_package(Threads REQUIRED)
    set(_telos_program "$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>")
    set(_telos_shared "$<NOT:${_telos_program}>")
    # yaml-cpp's own package config then finds its target defined and adds nothing.
    add_library(yaml-cpp INTERFACE IMPORTED)
    set_target_properties(yaml-cpp PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES ${TELOS_YAML_CPP_INCLUDE_DIR}
      INTERFACE_LINK_LIBRARIES
        "$<${_telos_program}:${TELOS_YAML_CPP_ARCHIVE}>;$<${_telos_shared}:${TELOS_YAML_CPP_SHARED}>")
    # FindSQLite3 makes SQLite::SQLite3 only when there is none.
    add_library(SQLite::SQLite3 INTERFACE IMPORTED)
    set_target_properties(SQLite::SQLite3 PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES ${TELOS_SQLITE3_INCLUDE_DIR}
      INTERFACE_LINK_LIBRARIES
        "$<${_telos_program}:${TELOS_SQLITE3_ARCHIVE}>;$<${_telos_program}:m>;$<${_telos_program}:${CMAKE_DL_LIBS}>;$<${_telos_program}:Threads::Threads>;$<${_telos_shared}:${TELOS_SQLITE3_SHARED}>")
  endif()
endif()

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
