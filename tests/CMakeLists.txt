find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the kinematics: Eigen and GoogleTest only.
add_executable(kinematics_tests
  unit/test_rotation.cpp
  unit/test_inverse_position.cpp
  unit/test_jacobians.cpp
  unit/test_singularity.cpp
  unit/test_dexterity.cpp)
target_link_libraries(kinematics_tests PRIVATE loci_kinematics GTest::gtest_main)
gtest_discover_tests(kinematics_tests PROPERTIES LABELS unit)

# Unit tests of sampling and refinement: no VTK either.
add_executable(fields_tests unit/test_sampling.cpp unit/test_refine.cpp)
target_link_libraries(fields_tests PRIVATE loci_fields GTest::gtest_main)
gtest_discover_tests(fields_tests PROPERTIES LABELS unit)

# Unit tests of the file readers.
add_executable(io_tests unit/test_manipulator_file.cpp unit/test_scene_file.cpp)
target_link_libraries(io_tests PRIVATE loci_io GTest::gtest_main)
target_compile_definitions(io_tests PRIVATE
  LOCI_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LOCI_SCENES="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(io_tests PROPERTIES LABELS unit)

# Unit tests of the curves of every paper figure (VTK's contouring, no rendering).
add_executable(render_tests render/test_contours.cpp)
target_link_libraries(render_tests PRIVATE loci_render loci_io GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE LOCI_SCENES="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(render_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# Tests that run the executable, as a user would, with DISPLAY unset.
add_executable(cli_tests cli/run_loci.cpp cli/test_pose_cli.cpp cli/test_render_cli.cpp)
target_link_libraries(cli_tests PRIVATE loci_kinematics nlohmann_json::nlohmann_json
  VTK::IOImage VTK::IOXML GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  LOCI_EXECUTABLE="$<TARGET_FILE:loci>"
  LOCI_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LOCI_SCENES="${PROJECT_SOURCE_DIR}/scenes")
add_dependencies(cli_tests loci)
gtest_discover_tests(cli_tests PROPERTIES LABELS cli)
