# The installed package, checked as another project would use it (tests/CMakeLists.txt, label
# install). Run with cmake -P and:
#   SOURCE_DIR, BUILD_DIR    the source tree and the build tree whose install rules are tested
#   WORK_DIR                 a directory of the build tree, emptied first: the prefix and the
#                            consumer's binary directories go there
#   BINDIR, LIBEXECDIR, INCLUDEDIR, LIBDIR
#                            CMAKE_INSTALL_BINDIR, _LIBEXECDIR, _INCLUDEDIR and _LIBDIR of the build
#   LOCI, KINEMATICS_LIBRARY, FIELDS_LIBRARY
#                            the built files the install step copies
#   GENERATOR, MAKE_PROGRAM, CXX_COMPILER, BUILD_TYPE, CXX_FLAGS, EXE_LINKER_FLAGS
#                            the build's, for the consumer (the asan build's libraries need the
#                            consumer built and linked with the same -fsanitize flags)
# Steps: install into WORK_DIR/prefix; check the installed tree (what is there, no VTK, no path
# of this machine's trees); configure, build and run tests/consumer against it; ask for versions
# the package must refuse.

foreach(var SOURCE_DIR BUILD_DIR WORK_DIR BINDIR LIBEXECDIR INCLUDEDIR LIBDIR LOCI KINEMATICS_LIBRARY
    FIELDS_LIBRARY GENERATOR CXX_COMPILER BUILD_TYPE)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "install test: ${var} not given")
  endif()
endforeach()
foreach(file ${LOCI} ${KINEMATICS_LIBRARY} ${FIELDS_LIBRARY})
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "install test: ${file} is not built; build the project first "
                        "(cmake --build ${BUILD_DIR})")
  endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# 1. Install.
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "install test: cmake --install ${BUILD_DIR} --prefix ${prefix} failed "
                      "(${status}):\n${output}")
endif()

# 2. The installed tree: exactly the executable, the two libraries, their headers and the package
# files.
set(cmake_dir ${prefix}/${LIBDIR}/cmake/loci)
set(include_dir ${prefix}/${INCLUDEDIR}/loci)
foreach(file ${BINDIR}/loci ${LIBEXECDIR}/loci/loci-render ${LIBDIR}/libloci_kinematics.a
    ${LIBDIR}/libloci_fields.a ${LIBDIR}/libloci_manipulator_file.a ${INCLUDEDIR}/loci/io/manipulator_file.hpp
    ${LIBDIR}/cmake/loci/lociConfig.cmake ${LIBDIR}/cmake/loci/lociConfigVersion.cmake
    ${LIBDIR}/cmake/loci/lociTargets.cmake)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "install test: ${file} is not installed under ${prefix}")
  endif()
endforeach()
string(JOIN "|" allowed "${BINDIR}/loci" "${LIBEXECDIR}/loci/loci-render"
  "${LIBDIR}/libloci_(kinematics|fields|manipulator_file)\\.a"
  "${LIBDIR}/cmake/loci/loci(Config|ConfigVersion|Targets|Targets-[a-z]+|ManipulatorFileTargets|ManipulatorFileTargets-[a-z]+)\\.cmake"
  "${INCLUDEDIR}/loci/(kinematics|fields|kinematics/families)/[a-z_0-9]+\\.hpp"
  "${INCLUDEDIR}/loci/io/(manipulator_file|input_error)\\.hpp")
file(GLOB_RECURSE installed RELATIVE ${prefix} ${prefix}/*)
foreach(file ${installed})
  if(NOT file MATCHES "^(${allowed})$")
    message(FATAL_ERROR "install test: ${file} is installed, but only loci and loci-render, the "
                        "kinematics, fields and manipulator-file libraries, their headers and "
                        "the CMake package should be")
  endif()
endforeach()

# Every header of src/kinematics (its families' folder too) and src/fields, and no other.
foreach(layer kinematics kinematics/families fields)
  file(GLOB source_headers RELATIVE ${SOURCE_DIR}/src/${layer} ${SOURCE_DIR}/src/${layer}/*.hpp)
  file(GLOB installed_headers RELATIVE ${include_dir}/${layer} ${include_dir}/${layer}/*.hpp)
  if(NOT source_headers STREQUAL installed_headers)
    message(FATAL_ERROR "install test: the headers installed in ${INCLUDEDIR}/loci/${layer} "
                        "(${installed_headers}) are not those of src/${layer} (${source_headers}); "
                        "list them in the FILE_SET of loci_${layer} (src/CMakeLists.txt)")
  endif()
endforeach()

# No VTK, no other layer of loci, and no path of this machine's source or build tree.
file(GLOB_RECURSE headers ${include_dir}/*.hpp)
file(GLOB cmake_files ${cmake_dir}/*.cmake)
foreach(file ${headers})
  file(STRINGS ${file} includes REGEX "^[ \t]*#[ \t]*include")
  foreach(line ${includes})
    if(line MATCHES "vtk|VTK")
      message(FATAL_ERROR "install test: ${file} includes VTK: ${line}")
    endif()
    if(line MATCHES "toml")
      message(FATAL_ERROR "install test: ${file} includes toml++: ${line}")
    endif()
    if(line MATCHES "\"" AND NOT line MATCHES "\"(kinematics|fields|kinematics/families)/[a-z_0-9]+\\.hpp\""
       AND NOT line MATCHES "\"io/(manipulator_file|input_error)\\.hpp\"")
      message(FATAL_ERROR "install test: ${file} includes a header not installed: ${line}")
    endif()
    # <Eigen/...> and the standard library's headers (lower case, no directory) only.
    if(line MATCHES "<" AND NOT line MATCHES "<(Eigen/[A-Za-z]+|[a-z_]+)>")
      message(FATAL_ERROR "install test: ${file} includes neither Eigen nor the standard "
                          "library: ${line}")
    endif()
  endforeach()
endforeach()
foreach(file ${cmake_files})
  file(STRINGS ${file} lines REGEX "VTK|vtk")
  foreach(line ${lines})
    if(NOT line MATCHES "^[ \t]*#")  # a comment may say so
      message(FATAL_ERROR "install test: ${file} names VTK (${line}): the package must not need it")
    endif()
  endforeach()
endforeach()
foreach(file ${headers} ${cmake_files})
  file(READ ${file} text)
  foreach(tree ${SOURCE_DIR} ${BUILD_DIR})
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "install test: ${file} holds the path ${tree} of this machine")
    endif()
  endforeach()
endforeach()

# The installed executable runs from the prefix.
execute_process(COMMAND ${prefix}/${BINDIR}/loci --version
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT status EQUAL 0 OR NOT output MATCHES "0\\.1\\.0")
  message(FATAL_ERROR "install test: the installed loci --version gave (${status}):\n${output}")
endif()

# ... and hands render over to the installed loci-render (PREFIX/libexec/loci).
execute_process(COMMAND ${prefix}/${BINDIR}/loci render --help
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT status EQUAL 0 OR NOT output MATCHES "--memory-budget")
  message(FATAL_ERROR "install test: the installed loci render --help gave (${status}):\n${output}")
endif()

# 3. A project of its own finds the package and builds against it, with the build's compiler and
# flags, and computes the paper's check lengths by the installed libraries.
# VTK is on this machine; the consumer is not let find it, as on a machine without it.
set(configure_args -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_DISABLE_FIND_PACKAGE_VTK=ON
  -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${EXE_LINKER_FLAGS}")
if(MAKE_PROGRAM)
  list(APPEND configure_args -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()

set(consumer ${WORK_DIR}/consumer)
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${consumer}
    ${configure_args} -DLOCI_HEADER_DIR=${include_dir}
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "install test: tests/consumer did not configure against ${prefix}:\n"
                      "${output}")
endif()
file(STRINGS ${consumer}/CMakeCache.txt loci_dir REGEX "^loci_DIR:")
if(NOT loci_dir STREQUAL "loci_DIR:PATH=${cmake_dir}")
  message(FATAL_ERROR "install test: find_package(loci) found ${loci_dir}, not ${cmake_dir}")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} --build ${consumer} --parallel 2
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "install test: tests/consumer did not build against ${prefix} (the "
                      "installed headers are compiled as every_header.cpp):\n${output}")
endif()

foreach(program paper_lengths sampled_lengths)
  execute_process(COMMAND ${consumer}/${program}
    RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE error)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "install test: the consumer's ${program} failed (${status}):\n"
                        "${output}${error}")
  endif()
  foreach(length 400.1622 233.9549 667.0713)
    string(FIND "${output}" "${length}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "install test: the consumer's ${program} did not print the paper's "
                          "length ${length} mm:\n${output}${error}")
    endif()
  endforeach()
  message(STATUS "${program}:\n${output}")
endforeach()

# The installed reader: the paper's file gives the paper's lengths; a bad file its message,
# naming the file, and exit status 2.
set(paper_file ${SOURCE_DIR}/tests/data/manipulators/paper.toml)
set(bad_file ${SOURCE_DIR}/tests/bad/manipulators/missing_platform.toml)
execute_process(COMMAND ${consumer}/manipulator_lengths ${paper_file}
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE error)
if(NOT status EQUAL 0 OR NOT output MATCHES "L1 = 400\\.1622 mm\nL2 = 233\\.9549 mm\nL3 = 667\\.0713 mm")
  message(FATAL_ERROR "install test: manipulator_lengths ${paper_file} gave (${status}):\n"
                      "${output}${error}")
endif()
message(STATUS "manipulator_lengths:\n${output}")
execute_process(COMMAND ${consumer}/manipulator_lengths ${bad_file}
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE error)
if(NOT status EQUAL 2 OR NOT error MATCHES "missing_platform\\.toml.*missing key 'platform'")
  message(FATAL_ERROR "install test: manipulator_lengths ${bad_file} gave (${status}), not 2 "
                      "and the reader's message:\n${output}${error}")
endif()

# 4. Versions the package must refuse: 9.0 (a later major version) and 0.0 (for 0.x, a minor
# version is a different interface: SameMinorVersion, src/CMakeLists.txt).
foreach(version 9.0 0.0)
  set(refused ${WORK_DIR}/consumer-${version})
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${refused}
      ${configure_args} -DLOCI_REQUESTED_VERSION=${version}
    RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(status EQUAL 0)
    message(FATAL_ERROR "install test: find_package(loci ${version}) succeeded against loci "
                        "0.1.0; lociConfigVersion.cmake must refuse it")
  endif()
  string(REGEX REPLACE "[ \t\r\n]+" " " unwrapped "${output}")  # CMake wraps its messages
  if(NOT unwrapped MATCHES "compatible with requested version \"${version}\"")
    message(FATAL_ERROR "install test: find_package(loci ${version}) failed, but not for its "
                        "version:\n${output}")
  endif()
endforeach()
