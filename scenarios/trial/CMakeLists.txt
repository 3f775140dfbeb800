# telos::scenarios_trial — one trial put together from a loaded scenario: the simulation and its
# step loop, the trial runner that sweeps and studies call, the hardware-in-the-loop trial,
# reference planning, move to start, the trial's summary, inference over recorded logs and the
# realism report.
telos_library(scenarios_trial
  SOURCES
    src/action_evidence.cpp
    src/device_log_recorder.cpp
    src/hil_trial.cpp
    src/log_inference.cpp
    src/measured_arm_plant.cpp
    src/motion_guard.cpp
    src/move_to_start.cpp
    src/realism_report.cpp
    src/realism_statistics.cpp
    src/reference_planning.cpp
    src/scenario_operator.cpp
    src/shared_references.cpp
    src/simulated_plant.cpp
    src/simulation.cpp
    src/trial_monitor.cpp
    src/trial_runner.cpp
    src/trial_status.cpp
    src/trial_summary.cpp
  DEPS
    telos::scenarios_loading telos::hardware telos::planners telos::models telos::core
    nlohmann_json::nlohmann_json
)
