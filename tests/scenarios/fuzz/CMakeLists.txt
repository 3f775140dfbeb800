# Fuzz properties of the scenario loader and the teleoperation-log reader: over their corpora in
# every build (the paper scenarios, and the small hand-written logs beside this file), and with
# libFuzzer in the `fuzz` preset (clang; TELOS_FUZZ=ON), bounded runs in .ci/run.
# The loader needs the loading library only and the log reader the models library only, so the
# fuzz build compiles neither trials, experiments, replays, the hardware bridge nor the planners.
set(scenario_loader_deps telos::scenarios_loading)
set(teleop_log_deps telos::models)
foreach(target scenario_loader teleop_log)
  add_executable(telos_${target}_corpus_runner ${target}_fuzz.cpp fuzz_corpus_main.cpp)
  target_link_libraries(telos_${target}_corpus_runner PRIVATE ${${target}_deps})
  telos_warnings(telos_${target}_corpus_runner)
  if(TELOS_FUZZ)
    add_executable(telos_${target}_fuzz ${target}_fuzz.cpp)
    target_link_libraries(telos_${target}_fuzz PRIVATE ${${target}_deps})
    target_compile_options(telos_${target}_fuzz PRIVATE -fsanitize=fuzzer)
    target_link_options(telos_${target}_fuzz PRIVATE -fsanitize=fuzzer)
    telos_warnings(telos_${target}_fuzz)
  endif()
endforeach()
add_test(NAME scenarios.fuzz_corpus_scenario_loader
         COMMAND telos_scenario_loader_corpus_runner ${PROJECT_SOURCE_DIR}/scenarios/paper)
add_test(NAME scenarios.fuzz_corpus_teleop_log
         COMMAND telos_teleop_log_corpus_runner ${CMAKE_CURRENT_SOURCE_DIR}/log_corpus)
