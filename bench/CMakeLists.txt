# Benchmarks (Google Benchmark): BENCHMARKS.md says how to run them and what they measured.
find_package(benchmark REQUIRED)
add_executable(bench_pipeline bench_pipeline.cpp)
target_link_libraries(bench_pipeline PRIVATE loci_batch loci_io benchmark::benchmark)
target_compile_definitions(bench_pipeline PRIVATE LOCI_SCENES="${PROJECT_SOURCE_DIR}/scenes")
