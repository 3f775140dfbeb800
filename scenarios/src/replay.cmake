# Replays of a trial: its trace read back, the scene and arm shapes per tick as page data, the
# self-contained HTML page, and stored sweep or study trials run again (docs/replay.md).
target_sources(telos_scenarios PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/replay_data.cpp
  ${CMAKE_CURRENT_LIST_DIR}/replay_page.cpp
  ${CMAKE_CURRENT_LIST_DIR}/replay_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/replay_trace.cpp
)
