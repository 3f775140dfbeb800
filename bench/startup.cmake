# How soon a `telos run` process reaches its first tick (the real binary, spawned).
telos_benchmark(startup_bench SOURCES startup_bench.cpp)
target_compile_definitions(startup_bench PRIVATE TELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 TELOS_BINARY="$<TARGET_FILE:telos>")
add_dependencies(startup_bench telos)
