telos_benchmark(operator_bench SOURCES operator_bench.cpp DEPS telos::models)
