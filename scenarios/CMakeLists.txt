# telos::scenarios — the layer that turns scenario files into trials and trials into experiments,
# in four libraries whose dependencies point one way (docs/design.md, "Layers"):
#
#   loading/      telos::scenarios_loading      scenario files, the strict YAML loader, the name
#                                               rule, the inference section, fit files
#   trial/        telos::scenarios_trial        one trial: the simulation, the trial runner, the
#                                               HIL trial, reference planning, move to start,
#                                               summaries, inference over recorded logs, realism
#   experiments/  telos::scenarios_experiments  many trials: sweeps, shards, merge, MPI, study,
#                                               the results database, the thread pool, progress
#   replay/       telos::scenarios_replay       a trial's trace or a stored trial replayed as a page
#
# Every public header keeps its path telos/scenarios/<name>.hpp. telos::scenarios links all four.
add_subdirectory(loading)
add_subdirectory(trial)
add_subdirectory(experiments)
add_subdirectory(replay)
telos_library(scenarios INTERFACE
  DEPS
    telos::scenarios_replay telos::scenarios_experiments telos::scenarios_trial
    telos::scenarios_loading
)
