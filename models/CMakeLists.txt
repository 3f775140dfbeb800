# telos::models — robot, world, operator, inference, assist and metrics, in one library.
# Each area lists its own sources in src/<area>/sources.cmake (target_sources on telos_models).
telos_library(models DEPS telos::core)
foreach(area robot world operator inference assist metrics)
  include(src/${area}/sources.cmake)
endforeach()

# The collision module: FCL's narrowphase (src/world/collision_narrowphase_fcl.cpp behind
# collision_narrowphase.hpp), loaded on the first exact collision answer (collision_module.hpp),
# so that no program maps FCL, libccd or octomap before it needs one; beside the planner module.
telos_module(telos_collision_fcl LOADED_BY telos_models MACRO TELOS_COLLISION_MODULE
  SOURCES src/world/collision_narrowphase_fcl.cpp
  LINKS fcl Eigen3::Eigen)
