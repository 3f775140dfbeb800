# telos::scenarios_replay — replays (docs/replay.md): a trial's trace read back, the scene and arm
# shapes per tick as page data, the self-contained HTML page, and a stored sweep or study trial
# run again from its database (which is why it sits above the experiments).
telos_library(scenarios_replay
  SOURCES
    src/replay_data.cpp
    src/replay_page.cpp
    src/replay_source.cpp
    src/replay_trace.cpp
  DEPS
    telos::scenarios_experiments telos::scenarios_trial telos::scenarios_loading telos::models
    telos::core nlohmann_json::nlohmann_json
)
