/// @file test_pose_cli.cpp
/// @brief `loci pose` as a user runs it: the JSON it prints, the human-readable form, help and
/// version. (Its bad inputs are in tests/bad/.)
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>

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
  for (const char* key : {"mechanism", "coordinates", "angles_deg", "convention", "lengths", "C",
                          "D", "det_C", "det_D", "D_omega", "det_D_omega", "det_D_omega_normalised",
                          "condition_number", "singularity"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["mechanism"], "spherical-3ups");
  EXPECT_EQ(j["coordinates"],
            nlohmann::json({{"theta1", 30.0}, {"theta2", 130.0}, {"theta3", 230.0}}));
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
    const PoseAnalysis p =
        analysePose(paperManipulator(), *findParametrisation(convention), angles);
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

TEST(PoseCli, ADegenerateDesignIsWarnedAboutNamingTheFile) {
  const std::string file = kData + "degenerate.toml";
  const test::RunResult r = runLoci({"pose", "10", "20", "30", "--manipulator", file, "--json"});
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.err.find("loci: warning: " + file + ": A1 is at the joint O"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("loci: warning: " + file + ": |A3| = |B3| = 30 mm"), std::string::npos)
      << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["singularity"], "type II");  // det D_ω ≡ 0
}

TEST(PoseCli, RepresentationSingularityIsReported) {
  const nlohmann::json j = poseJson({"60", "90", "100"});
  EXPECT_EQ(j["representation_singular"], true);
  EXPECT_EQ(j["singularity"], "none");
}

// The normalised determinant: det D_ω over Hadamard's bound Π 2 |A_i| |B_i|, written out here
// with the paper's numbers (|A_1| = √(30² + 240² + 360²), ...).
TEST(PoseCli, JsonHasTheNormalisedDeterminant) {
  const nlohmann::json j = poseJson({"30", "130", "230"});
  const Manipulator m = paperManipulator();
  double bound = 1;
  for (int i = 0; i < 3; ++i) bound *= 2 * m.base[i].norm() * m.platform[i].norm();
  EXPECT_DOUBLE_EQ(j["det_D_omega_normalised"].get<double>(),
                   j["det_D_omega"].get<double>() / bound);
  EXPECT_NEAR(j["det_D_omega_normalised"].get<double>(), 0.0290296, 1e-7);
  const nlohmann::json r = poseJson({"10", "20", "30", "--convention", "rotvec"});
  EXPECT_EQ(r["convention"], "rotvec");
  EXPECT_LE(std::abs(r["det_D_omega_normalised"].get<double>()), 1.0);
}

// The quaternion [w, x, y, z] is unit, has w ≥ 0, and turns vectors as the rotation matrix does
// (R v written out from q: v + 2w (u × v) + 2 u × (u × v), u = (x, y, z)).
TEST(PoseCli, JsonHasTheRotationAsAUnitQuaternion) {
  for (const char* convention : {"xyz", "extrinsic-zxz", "tilt-torsion", "rotvec"}) {
    const nlohmann::json j = poseJson({"30", "130", "230", "--convention", convention});
    ASSERT_TRUE(j.contains("quaternion")) << convention;
    const double w = j["quaternion"][0], x = j["quaternion"][1], y = j["quaternion"][2],
                 z = j["quaternion"][3];
    EXPECT_NEAR(w * w + x * x + y * y + z * z, 1.0, 1e-15) << convention;
    EXPECT_GE(w, 0.0);
    const Vec3 u(x, y, z);
    for (const Vec3& v : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.3, -0.2, 0.9)}) {
      const Vec3 turned = v + 2 * w * u.cross(v) + 2 * u.cross(u.cross(v));
      Vec3 byMatrix;
      for (int i = 0; i < 3; ++i)
        byMatrix[i] = j["rotation"][i][0].get<double>() * v[0] +
                      j["rotation"][i][1].get<double>() * v[1] +
                      j["rotation"][i][2].get<double>() * v[2];
      EXPECT_NEAR((turned - byMatrix).norm(), 0.0, 1e-14) << convention;
    }
  }
}

// Every parametrisation is taken by --convention.
TEST(PoseCli, EveryParametrisationIsTaken) {
  for (const Parametrisation& p : parametrisations())
    EXPECT_EQ(poseJson({"10", "20", "30", "--convention", std::string(p.name)})["convention"],
              p.name);
  EXPECT_EQ(poseJson({"10", "20", "30", "--convention", "intrinsic-xyz"})["convention"], "xyz");
}

TEST(PoseCli, HumanReadableOutputShowsTheLengths) {
  const test::RunResult r = runLoci({"pose", "30", "130", "230"});
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.out.find("L = (400.1622, 233.9549, 667.0713) mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("singularity   none"), std::string::npos) << r.out;
  // The units the figures and the schema use.
  EXPECT_NE(r.out.find("6.382846e+14 mm⁶"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("mm^"), std::string::npos) << r.out;
}

TEST(PoseCli, HelpAndVersionExitZero) {
  EXPECT_EQ(runLoci({"--help"}).exitStatus, 0);
  EXPECT_EQ(runLoci({"pose", "--help"}).exitStatus, 0);
  const test::RunResult v = runLoci({"--version"});
  EXPECT_EQ(v.exitStatus, 0);
  EXPECT_EQ(v.out.rfind("loci ", 0), 0u) << v.out;
}

// Bad argument lists are CTest cases of tests/bad/args (tests/bad/run_case.cmake).

// Negative angles are angles, not options.
TEST(PoseCli, NegativeAnglesAreAccepted) {
  const nlohmann::json j = poseJson({"-30", "-130", "-230"});
  EXPECT_EQ(j["angles_deg"], nlohmann::json({-30.0, -130.0, -230.0}));
}

// Issue 22: designs of the other families take their own coordinates. Each length is checked
// against |p + R b_i − a_i| written out here from the file's points; D_ω's rows against
// 2 [s_iᵀ, (c_i × s_i)ᵀ] likewise.
TEST(PoseCli, APlanar3RprDesignTakesXYPhi) {
  const nlohmann::json j = poseJson({"5", "5", "0", "--manipulator", kData + "merlet-3rpr.toml"});
  EXPECT_EQ(j["mechanism"], "planar-3rpr");
  EXPECT_EQ(j["coordinates"], nlohmann::json({{"x", 5.0}, {"y", 5.0}, {"phi", 0.0}}));
  EXPECT_FALSE(j.contains("convention"));  // its turn is its own angle
  // Merlet's example: L² = 50, 26, 25 at (5, 5, 0°).
  EXPECT_NEAR(j["lengths"][0].get<double>(), std::sqrt(50.0), 1e-12);
  EXPECT_NEAR(j["lengths"][1].get<double>(), std::sqrt(26.0), 1e-12);
  EXPECT_NEAR(j["lengths"][2].get<double>(), 5.0, 1e-12);
  // s_2 = (5, 5) + (4, 0) − (10, 0) = (−1, 5), c_2 = (4, 0): row 2 [−1, 5, 4 · 5 − 0].
  EXPECT_EQ(j["D_omega"][1], nlohmann::json({-2.0, 10.0, 40.0}));
  EXPECT_EQ(j["C"].size(), 3u);
  EXPECT_EQ(j["singularity"], "none");
  const double normalised = j["det_D_omega_normalised"].get<double>();
  EXPECT_GT(normalised, 0);
  EXPECT_LE(normalised, 1);
}

TEST(PoseCli, AGoughStewartDesignTakesItsPositionAndThreeAngles) {
  const nlohmann::json j = poseJson({"10", "-20", "420", "5", "-8", "12", "--manipulator",
                                     kData + "hexapod-general.toml", "--convention", "zyx"});
  EXPECT_EQ(j["mechanism"], "gough-stewart");
  EXPECT_EQ(j["convention"], "zyx");
  EXPECT_EQ(j["coordinates"]["z"], 420.0);
  EXPECT_EQ(j["coordinates"]["theta3"], 12.0);
  ASSERT_EQ(j["lengths"].size(), 6u);
  ASSERT_EQ(j["D_omega"].size(), 6u);
  const std::vector<std::array<double, 3>> base{{300, 40, 10},   {120, 280, -15}, {-170, 240, 20},
                                                {-290, -60, -5}, {-90, -300, 12}, {190, -220, -18}};
  const std::vector<std::array<double, 3>> platform{{140, 60, 8},    {20, 150, -12},
                                                    {-110, 100, 5},  {-150, -30, -9},
                                                    {-30, -160, 14}, {120, -90, -6}};
  // R as the JSON gives it (zyx's matrix), checked orthonormal, then used for the lengths.
  Eigen::Matrix3d r;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r(a, b) = j["rotation"][a][b].get<double>();
  EXPECT_LE((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  const Eigen::Vector3d p(10, -20, 420);
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d a(base[i][0], base[i][1], base[i][2]);
    const Eigen::Vector3d b(platform[i][0], platform[i][1], platform[i][2]);
    const Eigen::Vector3d s = p + r * b - a, moment = (r * b).cross(s);
    EXPECT_NEAR(j["lengths"][i].get<double>(), s.norm(), 1e-9 * s.norm()) << i;
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(j["D_omega"][i][c].get<double>(), 2 * s[c], 1e-9 * s.norm());
      EXPECT_NEAR(j["D_omega"][i][c + 3].get<double>(), 2 * moment[c], 1e-9 * moment.norm());
    }
  }
}

TEST(PoseCli, ADesignOfAnotherFamilySaysHowManyCoordinatesItTakes) {
  const test::RunResult r =
      runLoci({"pose", "30", "130", "230", "--manipulator", kData + "hexapod-general.toml"});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_EQ(r.err,
            "loci: pose: a gough-stewart design takes 6 coordinates, x y z theta1 theta2 theta3 "
            "(mm and degrees), got 3\n");
  // loci clearance of a pose of a position and an orientation asks which.
  const test::RunResult clearance =
      runLoci({"clearance", "5", "5", "0", "--manipulator", kData + "merlet-3rpr.toml"});
  EXPECT_EQ(clearance.exitStatus, 2);
  EXPECT_NE(clearance.err.find("a planar-3rpr pose has a position and an orientation: say "
                               "--within position"),
            std::string::npos)
      << clearance.err;
}

// `loci fk` of Merlet's 3-RPR: exactly its two real modes (the ALIAS manual), in x, y, φ; of a
// hexapod: refused (exit 2), naming the families that have forward kinematics.
TEST(PoseCli, FkOfAPlanar3RprGivesMerletsTwoModes) {
  const test::RunResult r = runLoci({"fk", "7.0710678118654755", "5.0990195135927845", "5",
                                     "--manipulator", kData + "merlet-3rpr.toml", "--json"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mechanism"], "planar-3rpr");
  ASSERT_EQ(j["modes"].size(), 2u);
  const auto& first = j["modes"][0]["coordinates"];
  const auto& second = j["modes"][1]["coordinates"];
  EXPECT_NEAR(first["x"].get<double>(), 5, 1e-7);
  EXPECT_NEAR(first["y"].get<double>(), 5, 1e-7);
  EXPECT_NEAR(first["phi"].get<double>(), 0, 1e-7);
  EXPECT_NEAR(second["x"].get<double>(), 3.369707132, 1e-7);
  EXPECT_NEAR(second["y"].get<double>(), 6.216516219, 1e-7);
  EXPECT_NEAR(second["phi"].get<double>(), -46.225285980, 1e-7);
  for (const auto& mode : j["modes"]) EXPECT_LE(mode["residual_mm"].get<double>(), 1e-9);
  const test::RunResult hexapod = runLoci({"fk", "400", "400", "400", "400", "400", "400",
                                           "--manipulator", kData + "hexapod-general.toml"});
  EXPECT_EQ(hexapod.exitStatus, 2);
  EXPECT_EQ(hexapod.err,
            "loci: fk: loci has no forward kinematics for the family gough-stewart; the "
            "families that have it: spherical-3ups, planar-3rpr, spherical-3rrr\n");
}

}  // namespace
}  // namespace loci
