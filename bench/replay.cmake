telos_benchmark(replay_bench SOURCES replay_bench.cpp DEPS telos::scenarios)
target_compile_definitions(replay_bench PRIVATE TELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
