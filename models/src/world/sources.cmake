target_sources(telos_models PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/collision_bounds.cpp
  ${CMAKE_CURRENT_LIST_DIR}/collision_module.cpp
  ${CMAKE_CURRENT_LIST_DIR}/collision_world.cpp
  ${CMAKE_CURRENT_LIST_DIR}/goal.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_shapes.cpp
)
