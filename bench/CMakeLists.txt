# Google Benchmark targets, one per hot path. Run them from the release preset:
#   tools/build.sh release && build/release/bench/<name>
telos_benchmark(kernel_bench SOURCES kernel_bench.cpp DEPS telos::core)
target_include_directories(kernel_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
foreach(area inference robot world planners operator scenarios sweep hardware replay startup)
  include(${area}.cmake)
endforeach()
