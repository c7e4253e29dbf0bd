/// @file test_clearance_cli.cpp
/// @brief `loci clearance` as a user runs it: the nearest orientation it names is singular by the
/// library's D_ω and at the stated geodesic angle from the pose, in every convention; it is zero
/// at that nearest pose; `loci fk` gives each mode the clearance of its own orientation; the
/// human output says the same numbers. (Its bad inputs are in tests/bad/args/.)
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinematics/jacobians.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/singularity.hpp"
#include "run_loci.hpp"

namespace loci {
namespace {

using test::runLoci;

Vec3 vectorOf(const nlohmann::json& v) {
  return Vec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}

std::string text(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

TEST(ClearanceCli, TheNearestOrientationIsSingularAtTheStatedAngleInEveryConvention) {
  const Manipulator m = paperManipulator();
  const Mat3 pose = orientation(defaultParametrisation(), radians(Vec3(30, 130, 230))).rotation;
  double previous = -1;
  for (const char* convention : {"xyz", "zyx", "intrinsic-zxz", "tilt-torsion", "rotvec"}) {
    const Parametrisation& c = *findParametrisation(convention);
    const Vec3 angles = degrees(c.coordinatesOf(pose));
    const test::RunResult r = runLoci({"clearance", text(angles[0]), text(angles[1]),
                                       text(angles[2]), "--convention", convention, "--json"});
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const double clearance = j["clearance_deg"].get<double>();
    EXPECT_GE(j["lower_bound_deg"].get<double>(), clearance - 1e-7);
    const Mat3 nearest = orientation(c, radians(vectorOf(j["nearest"]["angles_deg"]))).rotation;
    EXPECT_LE(std::abs(normalizedDetDOmega(m, jacobianDOmega(m, nearest).determinant())), 1e-11);
    EXPECT_NEAR(degrees(Eigen::AngleAxisd(pose.transpose() * nearest).angle()), clearance, 1e-9);
    // One orientation, one clearance, whatever the coordinates.
    if (previous >= 0) {
      EXPECT_NEAR(clearance, previous, 1e-9) << convention;
    }
    previous = clearance;
  }
  EXPECT_NEAR(previous, 7.2867574, 1e-6);  // as the brute-force test in kinematics_tests finds
}

TEST(ClearanceCli, IsZeroAtTheNearestSingularPose) {
  const nlohmann::json first =
      nlohmann::json::parse(runLoci({"clearance", "30", "130", "230", "--json"}).out);
  const Vec3 nearest = vectorOf(first["nearest"]["angles_deg"]);
  const test::RunResult r =
      runLoci({"clearance", text(nearest[0]), text(nearest[1]), text(nearest[2]), "--json"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_LT(nlohmann::json::parse(r.out)["clearance_deg"].get<double>(), 1e-9);
}

TEST(ClearanceCli, EachFkModeCarriesItsOwnClearance) {
  const test::RunResult fk = runLoci({"fk", "400.1622", "233.9549", "667.0713", "--json"});
  ASSERT_EQ(fk.exitStatus, 0) << fk.err;
  const nlohmann::json modes = nlohmann::json::parse(fk.out)["modes"];
  ASSERT_EQ(modes.size(), 6u);
  for (const nlohmann::json& mode : modes) {
    const Vec3 a = vectorOf(mode["angles_deg"]);
    const nlohmann::json alone = nlohmann::json::parse(
        runLoci({"clearance", text(a[0]), text(a[1]), text(a[2]), "--json"}).out);
    EXPECT_NEAR(mode["clearance_deg"].get<double>(), alone["clearance_deg"].get<double>(), 1e-9);
    EXPECT_GT(mode["clearance_deg"].get<double>(), 1.0);  // no mode is near-singular here
  }
}

TEST(ClearanceCli, TheHumanOutputSaysTheClearanceAndTheNearestPose) {
  const test::RunResult r = runLoci({"clearance", "30", "130", "230"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.out.find("clearance     7.286757° (geodesic angle to the nearest orientation "
                       "where det D_ω = 0)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("nearest       (θ₁, θ₂, θ₃) = (32.4000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("certified     no orientation nearer than 7.28675"), std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace loci
