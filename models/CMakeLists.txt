# telos::models — robot, world, operator, inference, assist and metrics, in one library.
# Each area lists its own sources in src/<area>/sources.cmake (target_sources on telos_models).
telos_library(models DEPS telos::core fcl)
foreach(area robot world operator inference assist metrics)
  include(src/${area}/sources.cmake)
endforeach()
