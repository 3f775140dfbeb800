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
telos_module(telos_ompl_planner LOADED_BY telos_planners MACRO TELOS_PLANNER_MODULE
  SOURCES module/ompl_joint_space_search.cpp
  LINKS telos::ompl Eigen3::Eigen)
