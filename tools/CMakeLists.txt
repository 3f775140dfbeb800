# The telos command-line tool. Each subcommand lives in its own command_<name>.cpp.
add_executable(telos
  telos/main.cpp
)
target_link_libraries(telos PRIVATE telos::scenarios telos::hardware telos::models telos::core
                                    CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(telos PRIVATE TELOS_VERSION="${PROJECT_VERSION}")
telos_warnings(telos)
