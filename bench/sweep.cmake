telos_benchmark(sweep_bench SOURCES sweep_bench.cpp DEPS telos::scenarios)
target_include_directories(sweep_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
