telos_benchmark(trial_bench SOURCES scenarios_bench.cpp DEPS telos::scenarios)
target_compile_definitions(trial_bench PRIVATE TELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Reading a scenario file alone: parse, content hash, every check.
telos_benchmark(scenario_load_bench SOURCES scenario_load_bench.cpp DEPS telos::scenarios)
target_compile_definitions(scenario_load_bench PRIVATE TELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
