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

# Unit tests of the file readers.
add_executable(io_tests unit/test_manipulator_file.cpp)
target_link_libraries(io_tests PRIVATE loci_io GTest::gtest_main)
target_compile_definitions(io_tests PRIVATE LOCI_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(io_tests PROPERTIES LABELS unit)

# Tests that run the executable, as a user would, with DISPLAY unset.
add_executable(cli_tests cli/run_loci.cpp cli/test_pose_cli.cpp)
target_link_libraries(cli_tests PRIVATE loci_kinematics nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  LOCI_EXECUTABLE="$<TARGET_FILE:loci>"
  LOCI_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(cli_tests loci)
gtest_discover_tests(cli_tests PROPERTIES LABELS cli)
