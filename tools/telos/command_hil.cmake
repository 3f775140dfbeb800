target_sources(telos PRIVATE ${CMAKE_CURRENT_LIST_DIR}/command_hil.cpp)
# `telos` links no ROS library: `telos hil` with a ros: robot or input, and `telos import
# rosbag`, continue in telos-ros, the same commands with the ROS 1 bridge linked in (docs/ros.md).
target_compile_definitions(telos PRIVATE TELOS_HAVE_ROS=0)
if(TARGET telos_hardware_ros)
  add_executable(telos-ros
    ${CMAKE_CURRENT_LIST_DIR}/child_process.cpp
    ${CMAKE_CURRENT_LIST_DIR}/command_hil.cpp
    ${CMAKE_CURRENT_LIST_DIR}/command_import.cpp
    ${CMAKE_CURRENT_LIST_DIR}/command_registry.cpp
    ${CMAKE_CURRENT_LIST_DIR}/main.cpp
    ${CMAKE_CURRENT_LIST_DIR}/phase_timeline.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ros_rig_registration.cpp
    ${CMAKE_CURRENT_LIST_DIR}/seed_option.cpp
    ${CMAKE_CURRENT_LIST_DIR}/set_option.cpp
    ${CMAKE_CURRENT_LIST_DIR}/startup_heap.cpp
  )
  target_include_directories(telos-ros PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(telos-ros PRIVATE telos::hardware_ros telos::scenarios telos::hardware
                                          CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_link_options(telos-ros PRIVATE LINKER:--as-needed)
  target_compile_definitions(telos-ros PRIVATE TELOS_VERSION="${PROJECT_VERSION}" TELOS_HAVE_ROS=1)
  telos_warnings(telos-ros)
  # Building the tool builds the program its ROS commands run in.
  add_dependencies(telos telos-ros)
endif()
