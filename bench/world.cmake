telos_benchmark(world_bench SOURCES world_bench.cpp DEPS telos::models)
target_include_directories(world_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
