find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the kinematics: Eigen and GoogleTest only.
add_executable(kinematics_tests
  unit/test_rotation.cpp
  unit/test_inverse_position.cpp
  unit/test_jacobians.cpp
  unit/test_singularity.cpp
  unit/test_dexterity.cpp
  unit/test_geometry_check.cpp
  unit/test_forward_position.cpp
  unit/test_clearance.cpp
  unit/test_path.cpp
  unit/test_mechanisms.cpp
  unit/test_mechanism_clearance.cpp
  unit/test_spherical_3rrr.cpp
  unit/test_spherical_3rrr_motion.cpp
  unit/test_assembly_mode_path.cpp)
target_link_libraries(kinematics_tests PRIVATE loci_kinematics GTest::gtest_main)
gtest_discover_tests(kinematics_tests PROPERTIES LABELS unit)

# Unit tests of sampling and refinement: no VTK either.
add_executable(fields_tests unit/test_sampling.cpp unit/test_refine.cpp unit/test_field.cpp
  unit/test_touch_curves.cpp
  unit/test_touch_zeros.cpp unit/test_box_jet.cpp
  unit/test_common_points.cpp)
target_link_libraries(fields_tests PRIVATE loci_fields GTest::gtest_main)
gtest_discover_tests(fields_tests PROPERTIES LABELS unit)

# Unit tests of the figure description: ticks, label markup, statements (no VTK).
add_executable(figure_tests unit/test_markup.cpp unit/test_statements.cpp unit/test_ticks.cpp)
target_link_libraries(figure_tests PRIVATE loci_figure GTest::gtest_main)
gtest_discover_tests(figure_tests PROPERTIES LABELS unit)

# Unit tests of the image metric on synthetic images.
add_executable(compare_tests unit/test_image_metric.cpp)
target_link_libraries(compare_tests PRIVATE loci_compare GTest::gtest_main)
gtest_discover_tests(compare_tests PROPERTIES LABELS unit)

# Unit tests of the file readers (scene files are read with the panel kinds' declarations of
# loci_figure: no VTK).
add_executable(io_tests unit/test_manipulator_file.cpp unit/test_scene_file.cpp
  unit/test_path_csv.cpp)
target_link_libraries(io_tests PRIVATE loci_io GTest::gtest_main)
target_compile_definitions(io_tests PRIVATE
  LOCI_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LOCI_SCENES="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(io_tests PROPERTIES LABELS unit)

# Unit tests of the curves of every paper figure (VTK's contouring, no rendering).
add_executable(render_tests render/test_contours.cpp render/test_compare_figures.cpp
  render/test_level_surface.cpp render/test_surface_mesh.cpp render/test_axes_box.cpp
  render/test_text.cpp render/test_families.cpp)
target_link_libraries(render_tests PRIVATE loci_render loci_io GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE
  LOCI_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LOCI_SCENES="${PROJECT_SOURCE_DIR}/scenes"
  LOCI_FIGURES="${CMAKE_CURRENT_SOURCE_DIR}/baselines")  # committed; no command writes there
gtest_discover_tests(render_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# Tests that run the executable, as a user would, with DISPLAY unset.
add_executable(cli_tests cli/run_loci.cpp cli/test_pose_cli.cpp cli/test_render_cli.cpp
  cli/test_compare_cli.cpp cli/test_referee_cli.cpp cli/test_volume_cli.cpp
  cli/test_fk_cli.cpp cli/test_clearance_cli.cpp cli/test_path_cli.cpp cli/test_stream_cli.cpp
  cli/test_shard_cli.cpp cli/test_vector_cli.cpp cli/test_provenance_cli.cpp
  cli/test_output_cli.cpp cli/test_startup_cli.cpp cli/test_layout_cli.cpp
  cli/test_spherical_3rrr_cli.cpp)
target_link_libraries(cli_tests PRIVATE loci_kinematics loci_manipulator_file loci_compare
  nlohmann_json::nlohmann_json
  VTK::IOImage VTK::IOXML OpenSSL::Crypto GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  LOCI_EXECUTABLE="$<TARGET_FILE:loci>"
  LOCI_VERSION="${PROJECT_VERSION}"
  LOCI_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LOCI_SCENES="${PROJECT_SOURCE_DIR}/scenes"
  LOCI_FIGURES="${CMAKE_CURRENT_SOURCE_DIR}/baselines")
add_dependencies(cli_tests loci)
gtest_discover_tests(cli_tests PROPERTIES LABELS cli)

# Image tests: one per scene in scenes/, rendered into the build tree and compared with its
# baseline in baselines/ (tests/README.md, "Image tests and baselines": how baselines are made,
# reviewed and updated). No loci command and no bootstrap step writes into baselines/; figures/,
# which `bootstrap.sh figures` rewrites, is checked against the committed digests instead.
set(LOCI_IMAGE_TEST_DIR ${PROJECT_BINARY_DIR}/image-tests)
set(LOCI_BASELINES ${CMAKE_CURRENT_SOURCE_DIR}/baselines)
set(LOCI_DIGESTS ${LOCI_BASELINES}/digests.txt)
function(loci_add_image_test scene baseline)
  cmake_parse_arguments(ARG "" "EXPECT;LABEL;PREFIX;OUT_DIR" "" ${ARGN})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME ${ARG_PREFIX}${name}
    COMMAND ${CMAKE_COMMAND} -DLOCI=$<TARGET_FILE:loci> -DSCENE=${scene} -DBASELINE=${baseline}
      -DOUT_DIR=${ARG_OUT_DIR} -DEXPECT=${ARG_EXPECT}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/image/image_test.cmake)
  set_tests_properties(${ARG_PREFIX}${name} PROPERTIES LABELS ${ARG_LABEL})
  if(ARG_LABEL STREQUAL "image")  # the renders digests.rendered checks
    set_tests_properties(${ARG_PREFIX}${name} PROPERTIES FIXTURES_SETUP loci-image-renders)
  endif()
endfunction()

file(GLOB LOCI_SCENE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.toml)
set(LOCI_SCENE_NAMES "")
foreach(scene ${LOCI_SCENE_FILES})
  get_filename_component(name ${scene} NAME_WE)
  loci_add_image_test(${scene} ${LOCI_BASELINES}/${name}.png
    EXPECT match LABEL image PREFIX image. OUT_DIR ${LOCI_IMAGE_TEST_DIR}/image)
  list(APPEND LOCI_SCENE_NAMES ${name})
endforeach()
set(LOCI_DIGEST_NAMES ${LOCI_SCENE_NAMES})  # every image test's scene, as digests.txt names it

# The referee scenes (data/scenes/referee), each guarded by its own baseline in
# baselines/referee, but the 3000 x 4500 one (its test compares it with large_1x instead).
file(GLOB LOCI_REFEREE_SCENES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/referee/*.toml)
foreach(scene ${LOCI_REFEREE_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  if(NOT name STREQUAL "large")
    loci_add_image_test(${scene} ${LOCI_BASELINES}/referee/${name}.png
      EXPECT match LABEL image PREFIX image.referee. OUT_DIR ${LOCI_IMAGE_TEST_DIR}/image/referee)
    list(APPEND LOCI_DIGEST_NAMES referee/${name})
  endif()
endforeach()

# The exact checks (tests/README.md): the digest of every image test's render (pixels and
# provenance but the version) against baselines/digests.txt, after the renders; and the
# committed figures/ against the same list, scene for scene.
add_executable(loci_figure_digest image/figure_digest.cpp)
target_link_libraries(loci_figure_digest PRIVATE loci_render loci_io)
string(REPLACE ";" "," LOCI_DIGEST_NAMES_ARG "${LOCI_DIGEST_NAMES}")
string(REPLACE ";" "," LOCI_SCENE_NAMES_ARG "${LOCI_SCENE_NAMES}")
add_test(NAME digests.rendered
  COMMAND ${CMAKE_COMMAND} -DDIGEST=$<TARGET_FILE:loci_figure_digest> -DLIST=${LOCI_DIGESTS}
    -DDIR=${LOCI_IMAGE_TEST_DIR}/image -DNAMES=${LOCI_DIGEST_NAMES_ARG} -DSCOPE=all
    -P ${CMAKE_CURRENT_SOURCE_DIR}/image/digest_test.cmake)
set_tests_properties(digests.rendered PROPERTIES LABELS "image;digest"
  FIXTURES_REQUIRED loci-image-renders)
add_test(NAME digests.figures
  COMMAND ${CMAKE_COMMAND} -DDIGEST=$<TARGET_FILE:loci_figure_digest> -DLIST=${LOCI_DIGESTS}
    -DDIR=${PROJECT_SOURCE_DIR}/figures -DNAMES=${LOCI_SCENE_NAMES_ARG} -DONLY_NAMED=ON
    -P ${CMAKE_CURRENT_SOURCE_DIR}/image/digest_test.cmake)
set_tests_properties(digests.figures PROPERTIES LABELS "image;digest")

# Tests of the tests: perturbed scenes must not pass for their unperturbed baselines.
file(GLOB LOCI_PERTURBED_SCENES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/perturbed/*.toml)
foreach(scene ${LOCI_PERTURBED_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  loci_add_image_test(${scene} ${LOCI_BASELINES}/${name}.png
    EXPECT differ LABEL perturbation PREFIX perturbed. OUT_DIR ${LOCI_IMAGE_TEST_DIR}/perturbation)
endforeach()
# ... the image tests' commands name baselines/ and never figures/, and the digest check fails
# for a figure replaced by another, a missing one and a stray one (image/image_selftest.cmake).
foreach(check baselines digests)
  add_test(NAME selftest.${check}
    COMMAND ${CMAKE_COMMAND} -DCHECK=${check} -DCTEST=${CMAKE_CTEST_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DDIGEST=$<TARGET_FILE:loci_figure_digest> -DWORK_DIR=${LOCI_IMAGE_TEST_DIR}/selftest
      -P ${CMAKE_CURRENT_SOURCE_DIR}/image/image_selftest.cmake)
  set_tests_properties(selftest.${check} PROPERTIES LABELS perturbation)
endforeach()

# The bad-input corpus: one test per file of bad/scenes, bad/manipulators, bad/paths and bad/args, each
# with its expected exit status and a fragment of the expected message (bad/run_case.cmake).
file(GLOB LOCI_BAD_CASES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/bad/scenes/*.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/bad/manipulators/*.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/bad/paths/*.csv
  ${CMAKE_CURRENT_SOURCE_DIR}/bad/args/*.args)
# The subcommands' names, read from the rows of their table (src/app/subcommands.cpp), for the
# cases whose message lists them ({subcommands} in an expect-message line).
file(STRINGS ${PROJECT_SOURCE_DIR}/src/app/subcommands.cpp LOCI_SUBCOMMAND_ROWS
  REGEX "^ *Subcommand{\"[a-z-]+\"")
set(LOCI_SUBCOMMANDS "")
foreach(row ${LOCI_SUBCOMMAND_ROWS})
  string(REGEX MATCH "Subcommand{\"([a-z-]+)\"" name "${row}")
  list(APPEND LOCI_SUBCOMMANDS ${CMAKE_MATCH_1})
endforeach()
list(JOIN LOCI_SUBCOMMANDS ", " LOCI_SUBCOMMANDS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/app/subcommands.cpp)
foreach(case ${LOCI_BAD_CASES})
  get_filename_component(kind ${case} DIRECTORY)
  get_filename_component(kind ${kind} NAME)
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME bad.${kind}.${name}
    COMMAND ${CMAKE_COMMAND} -DLOCI=$<TARGET_FILE:loci> -DCASE=${case}
      -DOUT=${PROJECT_BINARY_DIR}/bad-cases/${kind}.${name}
      -DSCENES=${PROJECT_SOURCE_DIR}/scenes -DFIGURES=${CMAKE_CURRENT_SOURCE_DIR}/baselines
      -DBAD=${CMAKE_CURRENT_SOURCE_DIR}/bad "-DSUBCOMMANDS=${LOCI_SUBCOMMANDS}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/bad/run_case.cmake)
  set_tests_properties(bad.${kind}.${name} PROPERTIES LABELS bad)
endforeach()

# The installed package: `cmake --install` of this build tree into build/install-test/prefix,
# then tests/consumer, a project of its own, configured against it with this build's compiler
# and flags, built and run (tests/install/install_test.cmake). Needs the build done first.
add_test(NAME install.package
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${PROJECT_BINARY_DIR}/install-test
    -DBINDIR=${CMAKE_INSTALL_BINDIR} -DLIBEXECDIR=${CMAKE_INSTALL_LIBEXECDIR}
    -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    -DLOCI=$<TARGET_FILE:loci> -DKINEMATICS_LIBRARY=$<TARGET_FILE:loci_kinematics>
    -DFIELDS_LIBRARY=$<TARGET_FILE:loci_fields>
    "-DGENERATOR=${CMAKE_GENERATOR}" -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(install.package PROPERTIES LABELS install TIMEOUT 120)
