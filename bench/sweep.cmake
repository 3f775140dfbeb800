telos_benchmark(sweep_bench SOURCES sweep_bench.cpp DEPS telos::scenarios)
target_include_directories(sweep_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The full default study (docs/study.md): trials per second on 1 and 2 threads.
telos_benchmark(study_bench SOURCES study_bench.cpp DEPS telos::scenarios)
target_compile_definitions(study_bench PRIVATE TELOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
