cmake_minimum_required(VERSION 3.25)
project(loci VERSION 0.1.0 DESCRIPTION "Singularity loci of a 3-DOF spherical parallel manipulator"
        LANGUAGES C CXX)  # C: VTK's config looks for MPI C

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LOCI_BUILD_TESTS "Build the test suite" ON)
option(LOCI_BUILD_BENCHMARKS "Build the benchmarks (bench/)" ON)
option(LOCI_FUZZ "Build the libFuzzer target (clang; the asan preset)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of scenes and figures
find_package(PkgConfig REQUIRED)
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo-pdf>=1.16 cairo-ft)  # PDF figures
find_package(Freetype REQUIRED)  # DejaVu Sans for cairo
find_package(ZLIB REQUIRED)  # PNG chunks' CRC-32, checked before a PNG is decoded
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonColor CommonCore CommonDataModel FiltersCore FiltersGeneral FiltersSources IOImage IOXML
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  OPTIONAL_COMPONENTS IOExportGL2PS RenderingGL2PSOpenGL2)  # bench/gl2ps_probe only
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict warnings inside std::string's operator+ (GCC bug 105329).
add_compile_options($<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)

include(GNUInstallDirs)  # bin/, lib/, include/ of `cmake --install` (src/CMakeLists.txt)
add_subdirectory(src)

if(LOCI_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(LOCI_FUZZ)
  # libFuzzer's coverage guidance in the parsers' own code only: instrumenting every comparison
  # of the kinematics too would slow the rest of the (sanitized) test suite by half.
  target_compile_options(loci_io PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(loci_manipulator_file PRIVATE -fsanitize=fuzzer-no-link)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

if(LOCI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
