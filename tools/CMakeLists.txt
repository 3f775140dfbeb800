# The telos command-line tool. Each subcommand lives in telos/command_<name>.cpp and lists its
# sources in telos/command_<name>.cmake (target_sources on `telos`); commands register
# themselves with telos/command_registry.hpp.
add_executable(telos
  telos/command_registry.cpp
  telos/main.cpp
  telos/child_process.cpp
  telos/phase_timeline.cpp
  telos/seed_option.cpp
  telos/set_option.cpp
  telos/startup_heap.cpp
)
foreach(command version infer fit_beta fit run validate sweep hil study merge replay import realism)
  include(telos/command_${command}.cmake)
endforeach()
target_include_directories(telos PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(telos PRIVATE telos::scenarios telos::hardware telos::planners telos::models
                                    telos::core CLI11::CLI11 nlohmann_json::nlohmann_json)
# Only the shared libraries a symbol of the program is taken from are recorded as needed, so that
# the dynamic loader maps and relocates nothing a run does not use (docs/performance.md).
target_link_options(telos PRIVATE LINKER:--as-needed)
telos_program_link_options(telos STATIC_CXX_RUNTIME)
target_compile_definitions(telos PRIVATE TELOS_VERSION="${PROJECT_VERSION}")
telos_warnings(telos)
# The OMPL planner module is opened at run time on a plan-cache miss (docs/robot.md), the
# collision module (FCL) by every command that simulates; building the tool builds both, so
# that a first run on a new machine can plan and check collisions.
add_dependencies(telos telos_ompl_planner telos_collision_fcl)

# telos-mpi-sweep: `telos sweep` with the MPI backend (telos::sweep_mpi, Open MPI) linked in.
# `telos` links no MPI, so that no other command loads it; under mpirun its sweep command
# replaces itself by this program, found beside it (docs/distributed.md).
get_property(_telos_have_mpi GLOBAL PROPERTY TELOS_HAVE_MPI)
if(_telos_have_mpi)
  add_executable(telos-mpi-sweep
    telos/child_process.cpp
    telos/command_registry.cpp
    telos/command_sweep.cpp
    telos/main.cpp
    telos/phase_timeline.cpp
    telos/register_sweep.cpp
    telos/seed_option.cpp
    telos/set_option.cpp
    telos/startup_heap.cpp
  )
  target_include_directories(telos-mpi-sweep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(telos-mpi-sweep PRIVATE telos::sweep_mpi telos::scenarios CLI11::CLI11
                                                nlohmann_json::nlohmann_json)
  target_link_options(telos-mpi-sweep PRIVATE LINKER:--as-needed)
  # Started by mpirun, whose own start-up dwarfs it: the shared C++ runtime stays.
  telos_program_link_options(telos-mpi-sweep)
  target_compile_definitions(telos-mpi-sweep PRIVATE TELOS_VERSION="${PROJECT_VERSION}"
                                                     TELOS_SWEEP_MPI_IN_PROCESS=1)
  telos_warnings(telos-mpi-sweep)
  # Building the tool builds the program its MPI sweeps run in.
  add_dependencies(telos telos-mpi-sweep)
endif()
add_subdirectory(fake_arm)
