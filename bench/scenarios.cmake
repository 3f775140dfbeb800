telos_benchmark(trial_bench SOURCES scenarios_bench.cpp DEPS telos::scenarios)
target_compile_definitions(trial_bench PRIVATE TELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
