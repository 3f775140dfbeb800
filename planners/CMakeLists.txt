# telos::planners — OMPL reference trajectories in joint space, IK, and the plan cache.
telos_library(planners
  SOURCES
    src/inverse_kinematics.cpp
    src/plan_cache.cpp
    src/plan_request.cpp
    src/plan_store.cpp
    src/reference_planner.cpp
    src/reference_trajectory.cpp
  DEPS telos::models telos::ompl
)
target_compile_definitions(telos_planners PRIVATE TELOS_VERSION="${PROJECT_VERSION}")
