# The libFuzzer target (clang only: the `asan` preset builds it with ASan and UBSan).
add_executable(fuzz_parsers fuzz_parsers.cpp)
target_link_libraries(fuzz_parsers PRIVATE loci_io loci_render)  # scene files: the panel kinds
target_compile_definitions(fuzz_parsers PRIVATE LOCI_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(fuzz_parsers PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(fuzz_parsers PRIVATE -fsanitize=fuzzer)

# A bounded run as a test: seeds from scenes/ and tests/bad/, new inputs kept in the build tree.
set(LOCI_FUZZ_SECONDS 60 CACHE STRING "How long the fuzz test runs, in seconds")
set(LOCI_FUZZ_CORPUS ${PROJECT_BINARY_DIR}/fuzz-corpus)
file(MAKE_DIRECTORY ${LOCI_FUZZ_CORPUS})
add_test(NAME fuzz.parsers
  COMMAND fuzz_parsers -max_total_time=${LOCI_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
    -max_len=4096 -print_final_stats=1 ${LOCI_FUZZ_CORPUS}
    ${PROJECT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_SOURCE_DIR}/../bad/scenes
    ${CMAKE_CURRENT_SOURCE_DIR}/../bad/manipulators ${CMAKE_CURRENT_SOURCE_DIR}/../bad/paths
    ${CMAKE_CURRENT_SOURCE_DIR}/../data)
set_tests_properties(fuzz.parsers PROPERTIES LABELS fuzz TIMEOUT 600)
