/// @file test_output_cli.cpp
/// @brief Numbers a reader can use, as a user reads them: no command writes a negative zero (in
/// text, JSON or CSV) at poses that make zeros; coordinates that loci finds for a rotation lie
/// in their parametrisation's range, even next to its ends (`loci fk`, `loci clearance`); at the
/// nearest singular pose κ is infinite and det D = det E · det D_ω; a design written in metres is
/// warned about; a stream's header of another convention names the convention.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "kinematics/inverse_position.hpp"
#include "kinematics/parametrisation.hpp"
#include "run_loci.hpp"

namespace loci {
namespace {

using test::runLoci;

const std::string kManipulators = LOCI_TEST_DATA "/manipulators/";

std::string text(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

std::filesystem::path writeFile(const std::string& name, const std::string& contents) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file) << contents;
  return file;
}

/// Every negative zero written as a number: "-0", "-0.000000", "-0.0", "-0e+00", "-0.000000e+00",
/// in any context but inside a longer number or a word.
std::vector<std::string> negativeZeros(const std::string& output) {
  static const std::regex pattern(R"((^|[^0-9A-Za-z_.])(-0+(\.0*)?([eE][-+]?[0-9]+)?)(?![0-9.]))");
  std::vector<std::string> found;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), pattern);
       it != std::sregex_iterator(); ++it)
    found.push_back((*it)[2].str());
  return found;
}

Vec3 vectorOf(const nlohmann::json& v) {
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

/// The lengths of the rotation of `coordinates` (degrees) of `convention`, as fk's arguments.
std::vector<std::string> lengthsOf(const char* convention, const Vec3& coordinates) {
  const Mat3 r = orientation(*findParametrisation(convention), radians(coordinates)).rotation;
  const Vec3 l = actuatorLengths(paperManipulator(), r);
  return {text(l[0]), text(l[1]), text(l[2])};
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(OutputCli, TheNegativeZeroPatternFindsNegativeZerosOnly) {
  EXPECT_EQ(negativeZeros("det D_ω -0.000000e+00 mm⁶"), std::vector<std::string>{"-0.000000e+00"});
  EXPECT_EQ(negativeZeros("(-0.000000, 1)"), std::vector<std::string>{"-0.000000"});
  EXPECT_EQ(negativeZeros("[-0.0,1]"), std::vector<std::string>{"-0.0"});
  EXPECT_EQ(negativeZeros("1,-0,2\n-0\n"), (std::vector<std::string>{"-0", "-0"}));
  EXPECT_EQ(negativeZeros("x -0e+00"), std::vector<std::string>{"-0e+00"});
  EXPECT_TRUE(negativeZeros("-0.5 -0.000001 -10 -1e-300 0.0 2026-01-02 x-0 -0.01").empty());
}

// Poses of zeros (the identity, −0 given, gimbal lock, the rotation vector's origin) through
// every command and every format: no "-0" of any form, on stdout or stderr.
TEST(OutputCli, NoCommandPrintsANegativeZero) {
  const std::vector<std::string> identityLengths = lengthsOf("xyz", Vec3::Zero());
  const std::vector<std::string> turned = lengthsOf("xyz", Vec3(0, 0, 10));
  const auto path =
      writeFile("loci-zeros-path.csv", "t,theta1,theta2,theta3\n-0,0,-0,0\n1,-0,0,10\n");
  const auto lengthsPath = writeFile(
      "loci-zeros-lengths.csv", "t,L1,L2,L3\n-0," + identityLengths[0] + "," + identityLengths[1] +
                                    "," + identityLengths[2] + "\n1," + turned[0] + "," +
                                    turned[1] + "," + turned[2] + "\n");
  const auto poses = writeFile("loci-zeros-poses.csv", "-0,0,-0\n0,90,0\n0,0,0\n");
  const auto lengths =
      writeFile("loci-zeros-lengths-stream.csv",
                identityLengths[0] + "," + identityLengths[1] + "," + identityLengths[2] + "\n");
  std::vector<std::vector<std::string>> commands;
  for (const char* convention : {"xyz", "tilt-torsion", "rotvec", "intrinsic-zxz"}) {
    const std::vector<std::string> c{"--convention", convention};
    for (const std::vector<std::string>& format : {std::vector<std::string>{}, {"--json"}}) {
      commands.push_back(with(with({"pose", "0", "0", "0"}, c), format));
      commands.push_back(with(with({"pose", "-0", "-0", "-0"}, c), format));
      commands.push_back(with(with({"pose", "0", "90", "0"}, c), format));
      commands.push_back(with(with(with({"fk"}, identityLengths), c), format));
      commands.push_back(with(with({"clearance", "-0", "0", "-0"}, c), format));
      commands.push_back(with(with({"pose", poses.string()}, c), format));
      commands.push_back(with(with({"fk", lengths.string()}, c), format));
      commands.push_back(with(with({"path", lengthsPath.string()}, c), format));
    }
  }
  for (const std::vector<std::string>& format : {std::vector<std::string>{}, {"--json"}})
    commands.push_back(with({"path", path.string()}, format));
  int zeros = 0;
  for (const std::vector<std::string>& command : commands) {
    const test::RunResult r = runLoci(command);
    std::string line;
    for (const std::string& a : command) line += a + " ";
    EXPECT_TRUE(r.exitStatus == 0 || r.exitStatus == 1) << line << r.err;
    EXPECT_FALSE(r.out.empty()) << line;
    EXPECT_EQ(negativeZeros(r.out), std::vector<std::string>{}) << line << "\n" << r.out;
    EXPECT_EQ(negativeZeros(r.err), std::vector<std::string>{}) << line << "\n" << r.err;
    zeros += r.out.find("0.000000") != std::string::npos ||
             r.out.find(",0,") != std::string::npos || r.out.find("[0,") != std::string::npos;
  }
  EXPECT_GT(zeros, static_cast<int>(commands.size()) / 2);  // zeros were written, as zeros
}

// θ3 = −1e-7° is 359.9999999°: in [0°, 360°) as JSON writes it, and "0.000000" in text (not
// "360.000000"); tilt-and-torsion's φ = −179.9999999° is "180.000000", its tilt in [0°, 180°];
// the rotation vector within 180°. Each mode's coordinates still give its rotation.
TEST(OutputCli, FkPrintsCoordinatesInTheirRangeNextToItsEnds) {
  struct Case {
    const char* convention;
    Vec3 pose;
    const char* printed;  // the mode's coordinates in text
  };
  for (const Case& k :
       {Case{"xyz", Vec3(30, 40, -1e-7), "(30.000000, 40.000000, 0.000000)"},
        Case{"zyx", Vec3(359.99999996, 20, 30), "(0.000000, 20.000000, 30.000000)"},
        Case{"tilt-torsion", Vec3(-179.9999999, 50, 20), "(180.000000, 50.000000, 20.000000)"},
        Case{"tilt-torsion", Vec3(10, -40, 20), "(-170.000000, 40.000000, 20.000000)"},
        Case{"rotvec", Vec3(0, 0, 179.99999), "(0.000000, 0.000000, 179.999990)"}}) {
    const Parametrisation& c = *findParametrisation(k.convention);
    const std::vector<std::string> lengths = lengthsOf(k.convention, k.pose);
    const test::RunResult human =
        runLoci(with(with({"fk"}, lengths), {"--convention", k.convention}));
    ASSERT_EQ(human.exitStatus, 0) << human.err;
    EXPECT_NE(human.out.find(k.printed), std::string::npos) << k.convention << "\n" << human.out;
    EXPECT_EQ(human.out.find("360.000000"), std::string::npos) << human.out;
    EXPECT_EQ(human.out.find("-180.000000"), std::string::npos) << human.out;
    const test::RunResult r =
        runLoci(with(with({"fk"}, lengths), {"--convention", k.convention, "--json"}));
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_GE(j["modes"].size(), 2u);
    for (const nlohmann::json& mode : j["modes"]) {
      const Vec3 q = vectorOf(mode["angles_deg"]);
      if (c.name == "rotvec") {
        EXPECT_LE(q.norm(), 180);
      } else if (c.name == "tilt-torsion") {
        EXPECT_TRUE(q[0] > -180 && q[0] <= 180 && q[1] >= 0 && q[1] <= 180 && q[2] > -180 &&
                    q[2] <= 180)
            << q.transpose();
      } else {
        for (int i = 0; i < 3; ++i) EXPECT_TRUE(q[i] >= 0 && q[i] < 360) << q.transpose();
      }
      const Vec3 l = actuatorLengths(paperManipulator(), orientation(c, radians(q)).rotation);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(l[i], std::stod(lengths[i]), 1e-9);
    }
  }
}

// The paper's check lengths in tilt-and-torsion angles: every tilt within [0°, 180°] (a tilt of
// 245.7° was printed before); and clearance's nearest pose in range too.
TEST(OutputCli, TiltAndTorsionTiltsAreWithinHalfATurn) {
  const test::RunResult r =
      runLoci({"fk", "400.1622", "233.9549", "667.0713", "--convention", "tilt-torsion", "--json"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["modes"].size(), 6u);
  for (const nlohmann::json& mode : j["modes"]) {
    const Vec3 q = vectorOf(mode["angles_deg"]);
    EXPECT_TRUE(q[0] > -180 && q[0] <= 180 && q[1] >= 0 && q[1] <= 180 && q[2] > -180 &&
                q[2] <= 180)
        << q.transpose();
  }
  for (const char* convention : {"tilt-torsion", "xyz", "rotvec"}) {
    const test::RunResult t =
        runLoci({"clearance", "10", "200", "350", "--convention", convention, "--json"});
    ASSERT_EQ(t.exitStatus, 0) << t.err;
    const Vec3 q = vectorOf(nlohmann::json::parse(t.out)["nearest"]["angles_deg"]);
    EXPECT_EQ(findParametrisation(convention)->inRangeDeg(q), q) << convention;
  }
}

// At the nearest singular pose of the check pose, as clearance gives it to the last bit: κ is
// infinite (σ_min ≤ 2⁻⁵² σ_max), printed `inf` and null, and det D is det E · det D_ω exactly.
TEST(OutputCli, AtTheNearestSingularPoseKappaIsInfiniteAndDetDIsItsFactors) {
  const test::RunResult c = runLoci({"clearance", "30", "130", "230", "--json"});
  ASSERT_EQ(c.exitStatus, 0) << c.err;
  const Vec3 q = vectorOf(nlohmann::json::parse(c.out)["nearest"]["angles_deg"]);
  const std::vector<std::string> pose{"pose", text(q[0]), text(q[1]), text(q[2])};
  const test::RunResult r = runLoci(with(pose, {"--json"}));
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["condition_number"].is_null()) << j["condition_number"];
  EXPECT_EQ(j["det_D"].get<double>(), j["det_E"].get<double>() * j["det_D_omega"].get<double>());
  const test::RunResult human = runLoci(pose);
  ASSERT_EQ(human.exitStatus, 0) << human.err;
  EXPECT_NE(human.out.find("\ncondition     inf  (of J = C⁻¹ D_ω)\n"), std::string::npos)
      << human.out;
  char detD[64];
  std::snprintf(detD, sizeof detD, "\ndet D         %.6e mm⁶\n",
                j["det_E"].get<double>() * j["det_D_omega"].get<double>() + 0.0);  // no −0
  EXPECT_NE(human.out.find(detD), std::string::npos) << detD << human.out;
  // An ordinary pose keeps its finite κ.
  EXPECT_TRUE(
      nlohmann::json::parse(runLoci({"pose", "30", "130", "230", "--json"}).out)["condition_number"]
          .is_number());
}

// The paper's design written in metres: read as mm, with a warning on stderr that says so; the
// exit status and the output are those of any design.
TEST(OutputCli, ADesignInMetresIsWarnedAbout) {
  const std::string file = kManipulators + "paper-in-metres.toml";
  const test::RunResult r = runLoci({"pose", "30", "130", "230", "--manipulator", file});
  EXPECT_EQ(r.exitStatus, 0);
  EXPECT_EQ(r.err, "loci: warning: " + file +
                       ": every |A_i| and |B_i| is under 10 mm (the largest 0.433705 mm): lengths "
                       "are in mm, and a design written in metres gives lengths a thousand times "
                       "too short\n");
  EXPECT_NE(r.out.find("L = (0.4002, 0.2340, 0.6671) mm"), std::string::npos) << r.out;
  const test::RunResult mm =
      runLoci({"pose", "30", "130", "230", "--manipulator", kManipulators + "paper.toml"});
  EXPECT_EQ(mm.exitStatus, 0);
  EXPECT_EQ(mm.err, "");
}

// A stream of poses whose header names another convention's coordinates says which.
TEST(OutputCli, AStreamHeaderOfAnotherConventionNamesIt) {
  const auto file = writeFile("loci-tilt-header.csv", "phi,theta,sigma\n10,20,30\n");
  const test::RunResult r = runLoci({"pose", file.string()});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(file.string() +
                       ":1: the header 'phi,theta,sigma' is not 'theta1,theta2,theta3' (the "
                       "coordinates of the convention given); it looks like --convention "
                       "tilt-torsion"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(runLoci({"pose", file.string(), "--convention", "tilt-torsion"}).exitStatus, 0);
}

}  // namespace
}  // namespace loci
