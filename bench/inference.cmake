# Intent inference: one step of the estimator bank and of rbii-2-adaptive, RBII-2 against a
# hand-written loop, and fitting (fit-beta, telos fit) on 20 logs x 3000 steps.
telos_benchmark(inference_bench SOURCES inference_bench.cpp DEPS telos::models)
target_include_directories(inference_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
