# The installable package (docs/library.md): `cmake --install` puts the static libraries and
# their headers, the `telos` tools, the paper's scenario files and the docs under the prefix, with
# a telosConfig.cmake that `find_package(telos)` reads. Imported targets: telos::core,
# telos::models, telos::planners, telos::hardware, the four scenarios libraries
# (telos::scenarios_loading, _trial, _experiments, _replay) and their umbrella telos::scenarios,
# the umbrella telos::telos (all of them), and telos::sweep_mpi when MPI is found.
include(CMakePackageConfigHelpers)

# telos::telos: every library a program outside the build may link, in one name.
telos_library(telos INTERFACE
  DEPS telos::scenarios telos::hardware telos::planners telos::models telos::core)

set(TELOS_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/telos)
install(EXPORT telosTargets NAMESPACE telos:: DESTINATION ${TELOS_CMAKE_INSTALL_DIR}
        COMPONENT development)
install(EXPORT telosMpiTargets NAMESPACE telos:: DESTINATION ${TELOS_CMAKE_INSTALL_DIR}
        COMPONENT development)
get_property(TELOS_PACKAGE_HAVE_MPI GLOBAL PROPERTY TELOS_HAVE_MPI)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/telosConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/telosConfig.cmake
                              INSTALL_DESTINATION ${TELOS_CMAKE_INSTALL_DIR}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
# 0.x: a new minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/telosConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/telosConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/telosConfigVersion.cmake
        DESTINATION ${TELOS_CMAKE_INSTALL_DIR} COMPONENT development)

install(TARGETS telos telos-fake-arm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The planner and collision modules (planners/ and models/CMakeLists.txt install them under
# lib/telos/) once more beside the Python extension, which looks for them beside itself.
if(TARGET telos_python)
  get_property(_telos_python_dir CACHE TELOS_PYTHON_INSTALL_DIR PROPERTY VALUE)
  install(FILES $<TARGET_FILE:telos_ompl_planner> $<TARGET_FILE:telos_collision_fcl>
          DESTINATION ${_telos_python_dir}/telos
          COMPONENT python)
endif()
# Beside telos: `telos sweep` under mpirun continues in the program next to its own executable.
if(TARGET telos-mpi-sweep)
  install(TARGETS telos-mpi-sweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# Beside telos too: `telos hil` with a ROS robot or input, and `telos import rosbag`, continue in it.
if(TARGET telos-ros)
  install(TARGETS telos-ros RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/paper/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/telos/scenarios/paper FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
# Scripts the commands run (the study report, the replay page and its key frames, the bag
# reader), installed where telos::data_file looks first: <prefix>/share/telos/.
install(FILES ${PROJECT_SOURCE_DIR}/tools/study_report.py ${PROJECT_SOURCE_DIR}/tools/telos_plot_style.py
              ${PROJECT_SOURCE_DIR}/tools/plot_results.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/telos/tools)
install(FILES ${PROJECT_SOURCE_DIR}/hardware/ros/scripts/rosbag_messages.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/telos/ros)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/studyreport/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/telos/tools/studyreport FILES_MATCHING PATTERN "*.py")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/replay/ DESTINATION ${CMAKE_INSTALL_DATADIR}/telos/replay)
