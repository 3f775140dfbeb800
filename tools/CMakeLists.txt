# The telos command-line tool. Each subcommand lives in telos/command_<name>.cpp and lists its
# sources in telos/command_<name>.cmake (target_sources on `telos`); commands register
# themselves with telos/command_registry.hpp.
add_executable(telos
  telos/command_registry.cpp
  telos/main.cpp
  telos/child_process.cpp
  telos/seed_option.cpp
  telos/set_option.cpp
)
foreach(command version infer fit_beta fit run validate sweep plot hil study merge replay import)
  include(telos/command_${command}.cmake OPTIONAL)
endforeach()
target_include_directories(telos PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(telos PRIVATE telos::sweep_mpi telos::scenarios telos::hardware telos::planners telos::models
                                    telos::core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(telos PRIVATE TELOS_VERSION="${PROJECT_VERSION}")
telos_warnings(telos)
add_subdirectory(fake_arm)
