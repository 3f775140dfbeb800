# command_infer.cpp also holds the output helpers (write_file_atomically, format_number) that
# command_fit_beta.cpp and command_fit.cpp use; the log and goal-file readers are library code.
target_sources(telos PRIVATE ${CMAKE_CURRENT_LIST_DIR}/command_infer.cpp)
