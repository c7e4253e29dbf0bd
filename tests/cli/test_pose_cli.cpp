/// @file test_pose_cli.cpp
/// @brief `loci pose` as a user runs it: the JSON it prints, and exit status 2 with a message
/// naming the culprit for every kind of bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinematics/pose.hpp"
#include "run_loci.hpp"

namespace loci {
namespace {

using test::runLoci;
const std::string kData = LOCI_TEST_DATA "/manipulators/";

nlohmann::json poseJson(const std::vector<std::string>& args) {
  std::vector<std::string> all{"pose"};
  all.insert(all.end(), args.begin(), args.end());
  all.push_back("--json");
  const test::RunResult r = runLoci(all);
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return nlohmann::json::parse(r.out);
}

TEST(PoseCli, JsonHasThePapersLengthsAndEveryKey) {
  const nlohmann::json j = poseJson({"30", "130", "230"});
  for (const char* key : {"angles_deg", "convention", "lengths", "C", "D", "det_C", "det_D",
                          "D_omega", "det_D_omega", "condition_number", "singularity"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["convention"], "xyz");
  EXPECT_EQ(j["angles_deg"], nlohmann::json({30.0, 130.0, 230.0}));
  EXPECT_NEAR(j["lengths"][0].get<double>(), 400.1622, 5e-5);
  EXPECT_NEAR(j["lengths"][1].get<double>(), 233.9549, 5e-5);
  EXPECT_NEAR(j["lengths"][2].get<double>(), 667.0713, 5e-5);
  EXPECT_EQ(j["singularity"], "none");
  EXPECT_EQ(j["representation_singular"], false);
  for (const char* m : {"C", "D", "D_omega"}) {
    ASSERT_EQ(j[m].size(), 3u) << m;
    for (const auto& row : j[m]) EXPECT_EQ(row.size(), 3u) << m;
  }
}

// Numbers are printed so that they parse back to the very same doubles.
TEST(PoseCli, JsonNumbersRoundTripExactly) {
  for (const char* convention : {"xyz", "zyx"}) {
    const Vec3 angles(12.345678901234567, 271.5, -33.25);
    const nlohmann::json j =
        poseJson({"12.345678901234567", "271.5", "-33.25", "--convention", convention});
    const PoseAnalysis p = analysePose(paperManipulator(), *findConvention(convention), angles);
    EXPECT_EQ(j["convention"], convention);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(j["lengths"][i].get<double>(), p.lengths[i]);
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(j["C"][i][k].get<double>(), p.c(i, k));
        EXPECT_EQ(j["D"][i][k].get<double>(), p.d(i, k));
        EXPECT_EQ(j["D_omega"][i][k].get<double>(), p.dOmega(i, k));
      }
    }
    EXPECT_EQ(j["det_C"].get<double>(), p.detC);
    EXPECT_EQ(j["det_D"].get<double>(), p.detD);
    EXPECT_EQ(j["det_D_omega"].get<double>(), p.detDOmega);
    EXPECT_EQ(j["condition_number"].get<double>(), p.conditionNumber);
  }
}

TEST(PoseCli, ManipulatorFileIsUsed) {
  const nlohmann::json paper = poseJson({"30", "130", "230"});
  const nlohmann::json fromFile =
      poseJson({"30", "130", "230", "--manipulator", kData + "paper.toml"});
  EXPECT_EQ(fromFile["lengths"], paper["lengths"]);
  const nlohmann::json other =
      poseJson({"30", "130", "230", "--manipulator", kData + "floats.toml"});
  EXPECT_NE(other["lengths"], paper["lengths"]);
}

TEST(PoseCli, RepresentationSingularityIsReported) {
  const nlohmann::json j = poseJson({"60", "90", "100"});
  EXPECT_EQ(j["representation_singular"], true);
  EXPECT_EQ(j["singularity"], "none");
}

TEST(PoseCli, HumanReadableOutputShowsTheLengths) {
  const test::RunResult r = runLoci({"pose", "30", "130", "230"});
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.out.find("L = (400.1622, 233.9549, 667.0713) mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("singularity   none"), std::string::npos) << r.out;
}

TEST(PoseCli, HelpAndVersionExitZero) {
  EXPECT_EQ(runLoci({"--help"}).exitStatus, 0);
  EXPECT_EQ(runLoci({"pose", "--help"}).exitStatus, 0);
  const test::RunResult v = runLoci({"--version"});
  EXPECT_EQ(v.exitStatus, 0);
  EXPECT_EQ(v.out.rfind("loci ", 0), 0u) << v.out;
}

struct BadArguments {
  const char* label;
  std::vector<std::string> arguments;
  std::string fragment;  // expected on stderr
  friend void PrintTo(const BadArguments& b, std::ostream* os) { *os << b.label; }
};

class PoseBadInput : public ::testing::TestWithParam<BadArguments> {};

TEST_P(PoseBadInput, ExitsTwoNamingTheCulprit) {
  const test::RunResult r = runLoci(GetParam().arguments);
  EXPECT_EQ(r.exitStatus, 2) << r.out << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(GetParam().fragment), std::string::npos)
      << "stderr: " << r.err << "\nexpected to contain: " << GetParam().fragment;
}

INSTANTIATE_TEST_SUITE_P(
    Arguments, PoseBadInput,
    ::testing::Values(
        BadArguments{"NotANumber", {"pose", "30", "abc", "230"}, "angle θ2 'abc': not a number"},
        BadArguments{
            "TrailingText", {"pose", "30deg", "130", "230"}, "angle θ1 '30deg': not a number"},
        BadArguments{
            "Nan", {"pose", "30", "130", "nan"}, "angle θ3 'nan': must be a finite number"},
        BadArguments{
            "Inf", {"pose", "inf", "130", "230"}, "angle θ1 'inf': must be a finite number"},
        BadArguments{"Overflow",
                     {"pose", "30", "1e999", "230"},
                     "angle θ2 '1e999': must be a finite number"},
        BadArguments{"TwoAngles", {"pose", "30", "130"}, "angles"},
        BadArguments{
            "FourAngles", {"pose", "30", "130", "230", "10"}, "angles: At Most 3 required"},
        BadArguments{"NoAngles", {"pose"}, "angles"},
        BadArguments{"UnknownConvention",
                     {"pose", "30", "130", "230", "--convention", "yxz"},
                     "--convention 'yxz': unknown convention (known: xyz, zyx)"},
        BadArguments{"UnknownSubcommand",
                     {"posture", "30", "130", "230"},
                     "unknown subcommand 'posture' (known: pose, compare, render, schema)"},
        BadArguments{"NoSubcommand", {}, "subcommand"},
        BadArguments{"UnknownOption", {"pose", "30", "130", "230", "--jsn"}, "--jsn"},
        BadArguments{
            "NegativeTolerance", {"pose", "30", "130", "230", "--tolerance", "-1"}, "--tolerance"},
        BadArguments{"MissingManipulator",
                     {"pose", "30", "130", "230", "--manipulator", "/nonexistent/m.toml"},
                     "/nonexistent/m.toml: cannot be opened for reading"},
        BadArguments{"BadManipulator",
                     {"pose", "30", "130", "230", "--manipulator", kData + "bad_nan.toml"},
                     kData + "bad_nan.toml:1:33: base[1][1]: must be finite, got nan"},
        BadArguments{"ManipulatorSyntax",
                     {"pose", "30", "130", "230", "--manipulator", kData + "bad_syntax.toml"},
                     kData + "bad_syntax.toml:2:"}),
    [](const auto& info) { return std::string(info.param.label); });

// Negative angles are angles, not options.
TEST(PoseCli, NegativeAnglesAreAccepted) {
  const nlohmann::json j = poseJson({"-30", "-130", "-230"});
  EXPECT_EQ(j["angles_deg"], nlohmann::json({-30.0, -130.0, -230.0}));
}

}  // namespace
}  // namespace loci
