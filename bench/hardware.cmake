# Pacer tick lateness at 100 Hz (idle and with the other core loaded) and the protocol's costs.
#   build/release/bench/hardware_bench --duration_s=60
telos_benchmark(hardware_bench SOURCES hardware_bench.cpp DEPS telos::hardware Threads::Threads)
