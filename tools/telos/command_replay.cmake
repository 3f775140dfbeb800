target_sources(telos PRIVATE ${CMAKE_CURRENT_LIST_DIR}/command_replay.cpp)
# The page template, its script and the key-frame script (overridable with --assets), and
# three.js from Debian's libjs-three (overridable with --three-js).
target_compile_definitions(telos PRIVATE
  TELOS_REPLAY_ASSETS="${PROJECT_SOURCE_DIR}/tools/replay"
  TELOS_THREE_JS="/usr/share/javascript/three/three.min.js")
