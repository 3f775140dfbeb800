# command_infer.cpp also holds the goal-file and log readers that command_fit_beta.cpp uses.
target_sources(telos PRIVATE ${CMAKE_CURRENT_LIST_DIR}/command_infer.cpp)
