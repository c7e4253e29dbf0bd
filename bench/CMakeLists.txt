# Benchmarks (Google Benchmark): BENCHMARKS.md says how to run them and what they measured.
find_package(benchmark REQUIRED)
add_executable(bench_pipeline bench_pipeline.cpp)
target_link_libraries(bench_pipeline PRIVATE loci_batch loci_io benchmark::benchmark)
target_compile_definitions(bench_pipeline PRIVATE LOCI_SCENES="${PROJECT_SOURCE_DIR}/scenes")

# The measurement behind the vector output's design (docs/rendering.md, "Vector figures"): built when VTK's
# GL2PS modules were found (the top-level CMakeLists.txt asks for them; VTK's CMake files need
# libjsoncpp-dev for them, which nothing else does).
if(TARGET VTK::IOExportGL2PS AND TARGET VTK::RenderingGL2PSOpenGL2)
add_executable(gl2ps_probe gl2ps_probe.cpp)
target_link_libraries(gl2ps_probe PRIVATE loci_render loci_io VTK::IOExportGL2PS VTK::RenderingGL2PSOpenGL2)
vtk_module_autoinit(TARGETS gl2ps_probe MODULES VTK::IOExportGL2PS VTK::RenderingGL2PSOpenGL2)
endif()
