# Uses the output helpers of command_infer.cpp (added by command_infer.cmake).
target_sources(telos PRIVATE ${CMAKE_CURRENT_LIST_DIR}/command_fit_beta.cpp)
