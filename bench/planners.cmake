telos_benchmark(planners_bench SOURCES planners_bench.cpp DEPS telos::planners)
target_include_directories(planners_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
