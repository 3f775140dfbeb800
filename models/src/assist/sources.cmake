target_sources(telos_models PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/blending.cpp
  ${CMAKE_CURRENT_LIST_DIR}/potential_field.cpp
)
