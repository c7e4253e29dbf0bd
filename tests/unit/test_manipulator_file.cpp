/// @file test_manipulator_file.cpp
/// @brief Manipulator files: good ones load exactly; a bad one's problems all come in one
/// message; missing files and directories are named. (Each file of tests/bad/manipulators is a
/// CTest case, labelled `bad`.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/input_error.hpp"
#include "io/manipulator_file.hpp"

namespace loci {
namespace {

const std::string kData = LOCI_TEST_DATA "/manipulators/";
const std::string kBad = LOCI_TEST_DATA "/../bad/manipulators/";

std::string errorOf(const std::string& file) {
  try {
    loadManipulatorFile(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ManipulatorFile, ThePapersGeometryLoadsExactly) {
  const Manipulator m = loadManipulatorFile(kData + "paper.toml");
  const Manipulator paper = paperManipulator();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.base[i], paper.base[i]) << i;
    EXPECT_EQ(m.platform[i], paper.platform[i]) << i;
  }
}

// Issue 22: a file names its family; without `mechanism`, the paper's.
TEST(ManipulatorFile, FilesOfOtherFamiliesLoadTheirDesigns) {
  const Parametrisation& xyz = *findParametrisation("xyz");
  const DesignFile planar = loadDesignFile(kData + "merlet-3rpr.toml");
  EXPECT_EQ(planar.family->name, "planar-3rpr");
  EXPECT_FALSE(planar.paper.has_value());
  PoseVector q(3);
  q << 5, 5, 0;
  // Merlet's design at (5, 5, 0°): L² = 50, 26, 25.
  const PoseVector lengths =
      planar.mechanism->kinematics(planar.mechanism->poseOf(xyz, q).pose).actuators;
  EXPECT_DOUBLE_EQ(lengths[0] * lengths[0], 50);
  EXPECT_DOUBLE_EQ(lengths[1] * lengths[1], 26);
  EXPECT_DOUBLE_EQ(lengths[2] * lengths[2], 25);
  // The mean |b_i| by default: (0 + 4 + 2√2) / 3.
  EXPECT_DOUBLE_EQ(planar.mechanism->characteristicLength(), (4 + 2 * std::sqrt(2.0)) / 3);
  const DesignFile hexapod = loadDesignFile(kData + "hexapod-general.toml");
  EXPECT_EQ(hexapod.family->name, "gough-stewart");
  EXPECT_EQ(hexapod.mechanism->dof(), 6);
  const DesignFile paper = loadDesignFile(kData + "paper.toml");
  EXPECT_EQ(paper.family->name, "spherical-3ups");
  ASSERT_TRUE(paper.paper.has_value());
  EXPECT_EQ(paper.paper->base[1], paperManipulator().base[1]);
  // The paper's reader refuses another family's file, naming it.
  EXPECT_NE(std::string(errorOf(kData + "merlet-3rpr.toml")).find("mechanism = \"planar-3rpr\""),
            std::string::npos);
}

TEST(ManipulatorFile, FloatsAndIntegersAreBothNumbers) {
  const Manipulator m = loadManipulatorFile(kData + "floats.toml");
  EXPECT_EQ(m.base[0], Vec3(-30.5, -240.0, -360.25));
  EXPECT_EQ(m.platform[2], Vec3(30.0, -210.0, 360.125));
}

// Each bad file of tests/bad/manipulators is a CTest case of its own (tests/bad/run_case.cmake).

TEST(ManipulatorFile, ReportsEveryProblemOfAFileAtOnce) {
  const std::string message = errorOf(kBad + "types.toml");
  EXPECT_NE(message.find(":1:8: base: expected an array"), std::string::npos) << message;
  EXPECT_NE(message.find(":2:58: platform[2][2]: expected a number (mm), got a boolean"),
            std::string::npos)
      << message;
}

TEST(ManipulatorFile, MissingFileAndDirectoryAreNamed) {
  EXPECT_EQ(errorOf(kData + "nonexistent.toml"),
            kData + "nonexistent.toml: cannot be opened for reading");
  EXPECT_EQ(errorOf(kData), kData + ": is a directory, not a TOML file");
}

}  // namespace
}  // namespace loci
