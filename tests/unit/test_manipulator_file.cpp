/// @file test_manipulator_file.cpp
/// @brief Manipulator files: good ones load exactly; each bad one is refused with a message
/// naming the file, the line and column, and the key.
#include <gtest/gtest.h>

#include <string>

#include "io/input_error.hpp"
#include "io/manipulator_file.hpp"

namespace loci {
namespace {

const std::string kData = LOCI_TEST_DATA "/manipulators/";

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

TEST(ManipulatorFile, FloatsAndIntegersAreBothNumbers) {
  const Manipulator m = loadManipulatorFile(kData + "floats.toml");
  EXPECT_EQ(m.base[0], Vec3(-30.5, -240.0, -360.25));
  EXPECT_EQ(m.platform[2], Vec3(30.0, -210.0, 360.125));
}

struct BadFile {
  const char* name;
  const char* fragment;  // expected in the message, after "FILE:"
  friend void PrintTo(const BadFile& b, std::ostream* os) { *os << b.name; }
};

class BadManipulatorFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadManipulatorFile, IsRefusedWithFileLineAndKey) {
  const std::string file = kData + GetParam().name;
  const std::string message = errorOf(file);
  EXPECT_EQ(message.rfind(file + ":", 0), 0u) << message;  // starts with the file's name
  EXPECT_NE(message.find(GetParam().fragment), std::string::npos)
      << "message: " << message << "\nexpected to contain: " << GetParam().fragment;
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BadManipulatorFile,
    ::testing::Values(
        BadFile{"bad_two_rows.toml",
                ":1:8: base: expected an array of three [x, y, z] rows, got an array of 2"},
        BadFile{"bad_short_row.toml",
                ":1:28: base[1]: expected [x, y, z] (three numbers, mm), got an array of 2"},
        BadFile{"bad_string.toml", ":2:36: platform[1][1]: expected a number (mm), got a string"},
        BadFile{"bad_nan.toml", ":1:33: base[1][1]: must be finite, got nan"},
        BadFile{"bad_inf.toml", ":2:58: platform[2][2]: must be finite, got inf"},
        BadFile{"bad_unknown_key.toml", ":3:1: unknown key 'platfrom'"},
        BadFile{"bad_syntax.toml", ":2:63: syntax error: Error while parsing array"},
        BadFile{"bad_missing_platform.toml", "missing key 'platform'"},
        BadFile{"bad_types.toml", "base: expected an array of three [x, y, z] rows, got a string"}),
    [](const auto& info) {
      std::string n = info.param.name;
      return n.substr(0, n.find('.'));
    });

TEST(ManipulatorFile, ReportsEveryProblemOfAFileAtOnce) {
  const std::string message = errorOf(kData + "bad_types.toml");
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
