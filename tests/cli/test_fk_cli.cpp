/// @file test_fk_cli.cpp
/// @brief `loci fk` as a user runs it: every mode's rotation reproduces the lengths by the
/// library's inverse position, its angles and quaternion are that rotation, the check pose is
/// among the paper's modes, and lengths nothing reaches give no mode, said plainly. (Its bad
/// inputs are in tests/bad/args/.)
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinematics/inverse_position.hpp"
#include "kinematics/parametrisation.hpp"
#include "run_loci.hpp"

namespace loci {
namespace {

using test::runLoci;

Mat3 matrixOf(const nlohmann::json& rows) {
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = rows[i][j].get<double>();
  return m;
}

TEST(FkCli, EveryModeReproducesTheLengthsInEveryConvention) {
  for (const char* convention : {"xyz", "zyx", "intrinsic-zxz", "tilt-torsion", "rotvec"}) {
    const test::RunResult r =
        runLoci({"fk", "400.1622", "233.9549", "667.0713", "--convention", convention, "--json"});
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["convention"], convention);
    EXPECT_EQ(j["lengths"], nlohmann::json({400.1622, 233.9549, 667.0713}));
    ASSERT_EQ(j["modes"].size(), 6u);  // as the library's dense-search test finds
    const Parametrisation& c = *findParametrisation(convention);
    bool checkPose = false;
    for (const nlohmann::json& mode : j["modes"]) {
      for (const char* key : {"angles_deg", "quaternion", "rotation", "det_D_omega", "singularity",
                              "condition_number", "clearance_deg", "merged"})
        EXPECT_TRUE(mode.contains(key)) << key;
      const Mat3 r3 = matrixOf(mode["rotation"]);
      const Vec3 l = actuatorLengths(paperManipulator(), r3);
      EXPECT_NEAR(l[0], 400.1622, 1e-9);
      EXPECT_NEAR(l[1], 233.9549, 1e-9);
      EXPECT_NEAR(l[2], 667.0713, 1e-9);
      const Vec3 angles(mode["angles_deg"][0].get<double>(), mode["angles_deg"][1].get<double>(),
                        mode["angles_deg"][2].get<double>());
      EXPECT_LT((orientation(c, radians(angles)).rotation - r3).norm(), 1e-12) << convention;
      const Eigen::Quaterniond q(
          mode["quaternion"][0].get<double>(), mode["quaternion"][1].get<double>(),
          mode["quaternion"][2].get<double>(), mode["quaternion"][3].get<double>());
      EXPECT_GE(q.w(), 0);
      EXPECT_LT((q.toRotationMatrix() - r3).norm(), 1e-12);
      const Mat3 paper =
          orientation(defaultParametrisation(), radians(Vec3(30, 130, 230))).rotation;
      checkPose = checkPose || (r3 - paper).norm() < 1e-5;  // the lengths are printed to 1e-4
    }
    EXPECT_TRUE(checkPose) << convention;
  }
}

TEST(FkCli, HumanReadableOutputListsTheModesNearestTheIdentityFirst) {
  const test::RunResult r = runLoci({"fk", "400.1622", "233.9549", "667.0713"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.out.find("6 assembly modes, nearest the identity first"), std::string::npos) << r.out;
  // The check pose is the nearest the identity of the six (rotation angle 134.7°).
  EXPECT_NE(r.out.find("mode 1        (θ₁, θ₂, θ₃) = (29.99999"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mode 6 "), std::string::npos);
}

TEST(FkCli, LengthsNothingReachesGiveNoModeAndSaySo) {
  const test::RunResult r = runLoci({"fk", "10", "10", "10"});
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.out.find("no orientation has these lengths (0 assembly modes)"), std::string::npos)
      << r.out;
  const test::RunResult j = runLoci({"fk", "10", "10", "10", "--json"});
  EXPECT_EQ(nlohmann::json::parse(j.out)["modes"].size(), 0u);
}

}  // namespace
}  // namespace loci
