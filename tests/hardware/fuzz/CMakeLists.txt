# The packet-parser fuzz property: over the checked-in corpus in every build, with libFuzzer in
# the `fuzz` preset (clang; TELOS_FUZZ=ON).
add_executable(telos_packet_corpus_runner corpus_runner.cpp)
target_link_libraries(telos_packet_corpus_runner PRIVATE telos::hardware)
telos_warnings(telos_packet_corpus_runner)
add_test(NAME hardware.fuzz_corpus
         COMMAND telos_packet_corpus_runner ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

if(TELOS_FUZZ)
  # Only the parser's own sources: the fuzz build need not compile the arm model.
  add_executable(telos_packet_fuzz packet_parser_fuzz.cpp
                                   ${PROJECT_SOURCE_DIR}/hardware/src/protocol.cpp
                                   ${PROJECT_SOURCE_DIR}/hardware/src/crc32.cpp)
  target_include_directories(telos_packet_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/hardware/include)
  target_link_libraries(telos_packet_fuzz PRIVATE telos::core)
  target_compile_options(telos_packet_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(telos_packet_fuzz PRIVATE -fsanitize=fuzzer)
  telos_warnings(telos_packet_fuzz)
endif()
