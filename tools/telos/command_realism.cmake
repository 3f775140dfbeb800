target_sources(telos PRIVATE ${CMAKE_CURRENT_LIST_DIR}/command_realism.cpp)
