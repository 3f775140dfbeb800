telos_benchmark(robot_bench SOURCES robot_bench.cpp DEPS telos::models)
target_include_directories(robot_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
