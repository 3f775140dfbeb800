target_sources(telos PRIVATE ${CMAKE_CURRENT_LIST_DIR}/command_sweep.cpp
                             ${CMAKE_CURRENT_LIST_DIR}/register_sweep.cpp)
