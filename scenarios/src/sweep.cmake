# The Monte Carlo sweep engine: grid, trial seeds, SQLite results, thread pool, summary.
target_sources(telos_scenarios PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/mpi_launch.cpp
  ${CMAKE_CURRENT_LIST_DIR}/results_database.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_merge.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_progress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_runner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_shard.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_spec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_summary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/thread_pool.cpp
)
target_link_libraries(telos_scenarios PUBLIC SQLite::SQLite3 Threads::Threads)
target_link_libraries(telos_scenarios PRIVATE nlohmann_json::nlohmann_json)

# The MPI backend (docs/distributed.md) is a library of its own, telos::sweep_mpi, so that only
# programs that run sweeps under mpirun (`telos-mpi-sweep`, to which `telos sweep` hands over
# under mpirun) link Open MPI; a program that runs trials or sweeps on threads, the `telos` tool
# included, links telos::scenarios alone. It is optional: without MPI,
# `telos sweep` under mpirun refuses to run, and everything else is unchanged. Its export set is
# separate (telosMpiTargets), imported by telosConfig.cmake only when MPI is found there too.
telos_library(sweep_mpi SOURCES ${CMAKE_CURRENT_LIST_DIR}/sweep_mpi.cpp DEPS telos::scenarios
              EXPORT telosMpiTargets)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  message(STATUS "telos: MPI found (MPI ${MPI_CXX_VERSION}): sweeps run under mpirun")
  target_compile_definitions(telos_sweep_mpi PRIVATE TELOS_HAVE_MPI=1)
  target_link_libraries(telos_sweep_mpi PRIVATE MPI::MPI_CXX)
  set_property(GLOBAL PROPERTY TELOS_HAVE_MPI ON)
else()
  message(STATUS "telos: MPI not found (install openmpi-bin libopenmpi-dev): sweeps use the "
                 "thread pool only; mpirun sweeps and their tests are off")
  target_compile_definitions(telos_sweep_mpi PRIVATE TELOS_HAVE_MPI=0)
  set_property(GLOBAL PROPERTY TELOS_HAVE_MPI OFF)
endif()
