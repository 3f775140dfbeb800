# telos::scenarios_experiments — many trials of a scenario: the Monte Carlo sweep engine (grid,
# trial seeds, shards, merge, the resumable SQLite results database, the thread pool, progress,
# the summary) and `telos study`, the paper's protocol with simulated subjects (docs/sweep.md,
# docs/study.md). Trials come in through the TrialRunner interface (trial_runner.hpp).
telos_library(scenarios_experiments
  SOURCES
    src/mpi_launch.cpp
    src/results_database.cpp
    src/study_plan.cpp
    src/study_robustness.cpp
    src/study_runner.cpp
    src/study_spec.cpp
    src/study_tables.cpp
    src/subject_population.cpp
    src/sweep_grid.cpp
    src/sweep_merge.cpp
    src/sweep_progress.cpp
    src/sweep_runner.cpp
    src/sweep_shard.cpp
    src/sweep_spec.cpp
    src/sweep_summary.cpp
    src/thread_pool.cpp
  DEPS
    telos::scenarios_trial telos::scenarios_loading telos::models telos::core SQLite::SQLite3
    Threads::Threads
)
target_link_libraries(telos_scenarios_experiments PRIVATE nlohmann_json::nlohmann_json)

# The MPI backend (docs/distributed.md) is a library of its own, telos::sweep_mpi, so that only
# programs that run sweeps under mpirun (`telos-mpi-sweep`, to which `telos sweep` hands over
# under mpirun) link Open MPI; a program that runs trials or sweeps on threads, the `telos` tool
# included, links telos::scenarios alone. It is optional: without MPI,
# `telos sweep` under mpirun refuses to run, and everything else is unchanged. Its export set is
# separate (telosMpiTargets), imported by telosConfig.cmake only when MPI is found there too.
telos_library(sweep_mpi SOURCES src/sweep_mpi.cpp DEPS telos::scenarios_experiments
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
