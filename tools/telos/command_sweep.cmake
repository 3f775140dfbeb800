# `telos sweep` runs trials through telos::scenarios::make_trial_runner, which the scenario
# loader defines. Until the telos_scenarios sources define it, the command is left out of the
# binary (its engine and tests build regardless); once it is defined, this reduces to the
# target_sources line.
get_target_property(_telos_scenario_sources telos_scenarios SOURCES)
set(_telos_have_trial_runner OFF)
foreach(_telos_source IN LISTS _telos_scenario_sources)
  if(NOT IS_ABSOLUTE "${_telos_source}")
    set(_telos_source "${PROJECT_SOURCE_DIR}/scenarios/${_telos_source}")
  endif()
  if(_telos_source MATCHES "\\.cpp$" AND EXISTS "${_telos_source}")
    file(STRINGS "${_telos_source}" _telos_hits REGEX "make_trial_runner\\(")
    if(_telos_hits)
      set(_telos_have_trial_runner ON)
    endif()
  endif()
endforeach()
# The sweep tests read this to pick the binary they drive (see tests/scenarios/sweep).
set_property(GLOBAL PROPERTY TELOS_HAVE_TRIAL_RUNNER ${_telos_have_trial_runner})
if(_telos_have_trial_runner)
  target_sources(telos PRIVATE ${CMAKE_CURRENT_LIST_DIR}/command_sweep.cpp)
else()
  message(STATUS "telos sweep: make_trial_runner is not defined yet; the command is not built")
endif()
