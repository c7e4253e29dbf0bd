/// @file test_compare_cli.cpp
/// @brief `loci compare` as a user runs it: exit 0 for a match, 1 for a difference (with the
/// metric and the threshold), 2 for a file that is missing or not a PNG; --diff.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "run_loci.hpp"

namespace loci {
namespace {

namespace fs = std::filesystem;
using test::runLoci;
const std::string kFigures = LOCI_FIGURES;

TEST(CompareCli, AFigureMatchesItself) {
  const test::RunResult r = runLoci({"compare", kFigures + "/fig02.png", kFigures + "/fig02.png"});
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.out.find("local change 0.0000 <= threshold 0.0200"), std::string::npos) << r.out;
}

TEST(CompareCli, DifferentFiguresDifferWithTheMetricAndADiffPicture) {
  const fs::path diff =
      fs::temp_directory_path() / ("loci-diff-" + std::to_string(getpid()) + ".png");
  const test::RunResult r = runLoci(
      {"compare", kFigures + "/fig11.png", kFigures + "/fig02.png", "--diff", diff.string()});
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  EXPECT_NE(r.out.find("> threshold 0.0200"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(diff));
  EXPECT_GT(fs::file_size(diff), 1000u);
  fs::remove(diff);
}

TEST(CompareCli, TheThresholdIsTheUsers) {
  const test::RunResult r =
      runLoci({"compare", kFigures + "/fig11.png", kFigures + "/fig02.png", "--threshold", "1"});
  EXPECT_EQ(r.exitStatus, 0) << r.out << r.err;
  EXPECT_EQ(
      runLoci({"compare", kFigures + "/fig02.png", kFigures + "/fig02.png", "--threshold", "-0.5"})
          .exitStatus,
      2);
}

TEST(CompareCli, DifferentSizesDiffer) {
  const test::RunResult r = runLoci({"compare", kFigures + "/fig05.png", kFigures + "/fig02.png"});
  EXPECT_EQ(r.exitStatus, 1);
  EXPECT_NE(r.out.find("sizes differ"), std::string::npos) << r.out;
}

TEST(CompareCli, MissingAndNonPngFilesExitTwo) {
  const test::RunResult missing =
      runLoci({"compare", "/nonexistent/a.png", kFigures + "/fig02.png"});
  EXPECT_EQ(missing.exitStatus, 2);
  EXPECT_NE(missing.err.find("/nonexistent/a.png: cannot be opened for reading"), std::string::npos)
      << missing.err;
  const fs::path text =
      fs::temp_directory_path() / ("loci-text-" + std::to_string(getpid()) + ".png");
  { std::ofstream(text) << "not an image"; }
  const test::RunResult notPng = runLoci({"compare", kFigures + "/fig02.png", text.string()});
  EXPECT_EQ(notPng.exitStatus, 2);
  EXPECT_NE(notPng.err.find(text.string() + ": not a PNG file"), std::string::npos) << notPng.err;
  fs::remove(text);
}

}  // namespace
}  // namespace loci
