/// @file test_stream_cli.cpp
/// @brief Many poses at once, as a user pipes them: `loci pose -` gives for each input line the
/// line that `loci pose` gives for that pose alone (CSV with a header, or JSON Lines equal to
/// `loci pose --json`); `loci fk -` likewise for `loci fk`; headers, blanks and comments skipped;
/// a bad line stops the stream naming its line, after the good lines before it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_loci.hpp"

namespace loci {
namespace {

using test::runLoci;

std::filesystem::path writeFile(const std::string& name, const std::string& text) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file) << text;
  return file;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

const std::vector<std::array<std::string, 3>> kPoses{
    {"30", "130", "230"}, {"0", "90", "0"}, {"-12.5", "400", "1e1"}, {"359.999", "0.001", "77"}};

TEST(StreamCli, PoseJsonLinesAreWhatPoseJsonSaysOfEachPose) {
  // A header, a blank line, a comment, and one line separated by blanks rather than commas.
  const auto file = writeFile("loci-poses.csv",
                              "theta1,theta2,theta3\n\n# four poses\n30,130,230\n0, 90, 0\n"
                              "-12.5  400\t1e1\r\n359.999,0.001,77");
  const test::RunResult r = runLoci({"pose", "-", "--json"}, 0, 0, {}, file.string());
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const std::vector<std::string> lines = linesOf(r.out);
  ASSERT_EQ(lines.size(), kPoses.size());
  for (std::size_t k = 0; k < kPoses.size(); ++k) {
    const test::RunResult alone =
        runLoci({"pose", kPoses[k][0], kPoses[k][1], kPoses[k][2], "--json"});
    EXPECT_EQ(nlohmann::json::parse(lines[k]), nlohmann::json::parse(alone.out)) << k;
  }
  std::filesystem::remove(file);
}

// Issue 22: a design of another family streams its own coordinates, six for a hexapod.
TEST(StreamCli, AHexapodsPosesStreamAsPoseJsonSaysOfEach) {
  const std::string design = LOCI_TEST_DATA "/manipulators/hexapod-general.toml";
  const std::vector<std::vector<std::string>> poses{{"10", "-20", "420", "5", "-8", "12"},
                                                    {"0", "0", "500", "0", "0", "0"}};
  const auto file = writeFile("loci-hexapod-poses.csv",
                              "x,y,z,theta1,theta2,theta3\n10,-20,420,5,-8,12\n0 0 500 0 0 0\n");
  const test::RunResult r =
      runLoci({"pose", "-", "--json", "--manipulator", design}, 0, 0, {}, file.string());
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const std::vector<std::string> lines = linesOf(r.out);
  ASSERT_EQ(lines.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    std::vector<std::string> args{"pose"};
    args.insert(args.end(), poses[k].begin(), poses[k].end());
    for (const std::string a : {"--json", "--manipulator"}) args.push_back(a);
    args.push_back(design);
    EXPECT_EQ(nlohmann::json::parse(lines[k]), nlohmann::json::parse(runLoci(args).out)) << k;
  }
  const test::RunResult csv =
      runLoci({"pose", "-", "--manipulator", design}, 0, 0, {}, file.string());
  ASSERT_EQ(csv.exitStatus, 0) << csv.err;
  EXPECT_EQ(linesOf(csv.out)[0],
            "x,y,z,theta1,theta2,theta3,L1,L2,L3,L4,L5,L6,det_C,det_D,det_D_omega,"
            "det_D_omega_normalised,det_E,condition_number,singularity,representation_singular,"
            "qw,qx,qy,qz");
  // Three numbers on a hexapod's line: refused naming the line and the six it needs.
  const auto bad = writeFile("loci-hexapod-bad.csv", "10,-20,420,5,-8,12\n1,2,3\n");
  const test::RunResult refused =
      runLoci({"pose", "-", "--manipulator", design}, 0, 0, {}, bad.string());
  EXPECT_EQ(refused.exitStatus, 2);
  EXPECT_NE(
      refused.err.find("standard input:2: 3 fields, expected six: x,y,z,theta1,theta2,theta3"),
      std::string::npos)
      << refused.err;
  std::filesystem::remove(file);
  std::filesystem::remove(bad);
}

TEST(StreamCli, PoseCsvHasAHeaderAndTheNumbersOfEachPose) {
  const auto file = writeFile("loci-poses-zyx.csv", "10,20,30\n40,50,60\n");
  const test::RunResult r = runLoci({"pose", file.string(), "--convention", "zyx"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const std::vector<std::string> lines = linesOf(r.out);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0],
            "theta1,theta2,theta3,L1,L2,L3,det_C,det_D,det_D_omega,det_D_omega_normalised,det_E,"
            "condition_number,singularity,representation_singular,qw,qx,qy,qz");
  const nlohmann::json alone = nlohmann::json::parse(
      runLoci({"pose", "40", "50", "60", "--convention", "zyx", "--json"}).out);
  std::vector<std::string> fields;
  std::istringstream in(lines[2]);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  ASSERT_EQ(fields.size(), 18u);
  EXPECT_EQ(std::stod(fields[4]), alone["lengths"][1].get<double>());
  EXPECT_EQ(std::stod(fields[8]), alone["det_D_omega"].get<double>());
  EXPECT_EQ(fields[12], alone["singularity"].get<std::string>());
  EXPECT_EQ(std::stod(fields[14]), alone["quaternion"][0].get<double>());
  std::filesystem::remove(file);
}

TEST(StreamCli, FkJsonLinesAreWhatFkJsonSaysOfEachLine) {
  const auto file = writeFile("loci-lengths.csv", "L1,L2,L3\n400.1622,233.9549,667.0713\n1,1,1\n");
  const test::RunResult r = runLoci({"fk", "-", "--json"}, 0, 0, {}, file.string());
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const std::vector<std::string> lines = linesOf(r.out);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(
      nlohmann::json::parse(lines[0]),
      nlohmann::json::parse(runLoci({"fk", "400.1622", "233.9549", "667.0713", "--json"}).out));
  EXPECT_EQ(nlohmann::json::parse(lines[1])["modes"].size(), 0u);
  const test::RunResult csv = runLoci({"fk", file.string()});
  const std::vector<std::string> rows = linesOf(csv.out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].substr(0, 29), "400.1622,233.9549,667.0713,6,");
  EXPECT_EQ(std::count(rows[1].begin(), rows[1].end(), ','), 43);  // 4 + 8 modes × 5 columns
  EXPECT_EQ(rows[2], "1,1,1,0" + std::string(40, ','));
  std::filesystem::remove(file);
}

TEST(StreamCli, ABadLineStopsTheStreamNamingItsLine) {
  const auto file =
      writeFile("loci-bad-poses.csv", "30,130,230\n31,131,231\n32,x,232\n33,133,233\n");
  const test::RunResult r = runLoci({"pose", "-"}, 0, 0, {}, file.string());
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_NE(r.err.find("standard input:3: theta2 'x': not a number"), std::string::npos) << r.err;
  EXPECT_EQ(linesOf(r.out).size(), 3u);  // the header and the two good lines, nothing after
  const test::RunResult f = runLoci({"fk", file.string()});
  EXPECT_EQ(f.exitStatus, 2);
  EXPECT_NE(f.err.find("loci-bad-poses.csv:3: L2 'x': not a number"), std::string::npos) << f.err;
  EXPECT_EQ(linesOf(f.out).size(), 3u);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace loci
