# telos-fake-arm: a robot driver process that speaks the telos protocol on 127.0.0.1 and simulates
# the MICO, with fault injection (docs/hardware.md).
add_executable(telos-fake-arm main.cpp)
target_link_libraries(telos-fake-arm PRIVATE telos::hardware telos::core CLI11::CLI11
                                             nlohmann_json::nlohmann_json)
telos_warnings(telos-fake-arm)
