# telos::planners — reference trajectories in joint space, IK, and the plan cache.
telos_library(planners
  SOURCES
    src/inverse_kinematics.cpp
    src/plan_cache.cpp
    src/plan_request.cpp
    src/plan_store.cpp
    src/planner_module.cpp
    src/reference_planner.cpp
    src/reference_trajectory.cpp
  DEPS telos::models ${CMAKE_DL_LIBS}
)
target_compile_definitions(telos_planners PRIVATE TELOS_VERSION="${PROJECT_VERSION}")

# The planner module: the OMPL joint-space search (module/), a shared object the library loads
# with dlopen on the first plan it computes (planner_module.hpp), so that no program maps OMPL,
# ODE or Boost unless it plans. It links no telos code (the interface is header-only), only OMPL.
# Built into <build>/<libdir>/telos/ and installed into <prefix>/<libdir>/telos/: the same path
# relative to the program's directory (tools/ in the build tree, bin/ installed).
add_library(telos_ompl_planner MODULE module/ompl_joint_space_search.cpp)
target_include_directories(telos_ompl_planner PRIVATE
                           ${CMAKE_CURRENT_SOURCE_DIR}/include
                           $<TARGET_PROPERTY:telos_core,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(telos_ompl_planner PRIVATE telos::ompl Eigen3::Eigen)
set_target_properties(telos_ompl_planner PROPERTIES
  PREFIX ""
  OUTPUT_NAME telos_ompl_planner
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/telos
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
telos_warnings(telos_ompl_planner)
install(TARGETS telos_ompl_planner LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/telos)
# Whatever links the planners builds the module it loads.
add_dependencies(telos_planners telos_ompl_planner)

file(RELATIVE_PATH _telos_module_relative ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/telos)
target_compile_definitions(telos_planners PRIVATE
  TELOS_PLANNER_MODULE_RELATIVE_DIR="${_telos_module_relative}"
  TELOS_PLANNER_MODULE_INSTALL_PATH="${CMAKE_INSTALL_FULL_LIBDIR}/telos/telos_ompl_planner.so"
  TELOS_PLANNER_MODULE_BUILD_PATH="$<TARGET_FILE:telos_ompl_planner>")
