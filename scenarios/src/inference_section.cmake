target_sources(telos_scenarios PRIVATE ${CMAKE_CURRENT_LIST_DIR}/inference_section.cpp
                                       ${CMAKE_CURRENT_LIST_DIR}/fit_file.cpp
                                       ${CMAKE_CURRENT_LIST_DIR}/log_inference.cpp)
