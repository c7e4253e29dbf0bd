# A project of its own that uses an installed loci, as another project would: configure it with
# CMAKE_PREFIX_PATH=<the prefix of `cmake --install`>. The install test (tests/install/) builds
# and runs it.
cmake_minimum_required(VERSION 3.25)
project(loci_consumer LANGUAGES CXX)

# The version asked for; the install test asks for others, which must be refused.
set(LOCI_REQUESTED_VERSION 0.1 CACHE STRING "The version of loci to ask find_package for")
find_package(loci ${LOCI_REQUESTED_VERSION} REQUIRED COMPONENTS kinematics fields manipulator_file)

# The paper's check lengths, by the kinematics alone (Eigen only).
add_executable(paper_lengths main.cpp)
target_link_libraries(paper_lengths PRIVATE loci::kinematics)

# The same lengths sampled on a plane by the fields layer (which also needs threads).
add_executable(sampled_lengths sampled_lengths.cpp)
target_link_libraries(sampled_lengths PRIVATE loci::fields)

# A manipulator file read by the installed reader (toml++ behind it, not in its headers).
add_executable(manipulator_lengths manipulator_lengths.cpp)
target_link_libraries(manipulator_lengths PRIVATE loci::manipulator_file)

# Every installed header in one file, compiled with nothing but Eigen and the installed
# include/loci (LOCI_HEADER_DIR; the install test sets it): a header that includes one not
# installed, or VTK, fails here. By -I, not as loci::fields's imported (-isystem) directory, so
# that the headers' warnings are not hidden and are errors.
set(LOCI_HEADER_DIR "" CACHE PATH "The installed include/loci, to compile every header")
if(LOCI_HEADER_DIR)
  file(GLOB_RECURSE headers RELATIVE ${LOCI_HEADER_DIR} ${LOCI_HEADER_DIR}/*.hpp)
  if(NOT headers)
    message(FATAL_ERROR "no headers under ${LOCI_HEADER_DIR}")
  endif()
  set(includes "")
  foreach(header ${headers})
    string(APPEND includes "#include \"${header}\"\n")
  endforeach()
  file(WRITE ${CMAKE_BINARY_DIR}/every_header.cpp "${includes}")
  add_library(every_header OBJECT ${CMAKE_BINARY_DIR}/every_header.cpp)
  target_include_directories(every_header PRIVATE ${LOCI_HEADER_DIR})
  target_link_libraries(every_header PRIVATE Eigen3::Eigen)  # found by find_package(loci)
  target_compile_features(every_header PRIVATE cxx_std_20)
  target_compile_options(every_header PRIVATE -Wall -Wextra -Wpedantic -Werror)
endif()
