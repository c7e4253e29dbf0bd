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

#include "io/manipulator_file.hpp"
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

// Issue 22: the other families, within the positions and within the orientations. The nearest
// pose is singular by the library's normalised determinant (the design read by the library
// from the same file) and at the distance given; a hexapod's search within its orientations
// that stops at its work limit says so, and what is undecided.
TEST(ClearanceCli, TheOtherFamiliesClearancesAreWithinTheirPositionsOrOrientations) {
  const std::string data = LOCI_TEST_DATA "/manipulators/";
  struct Case {
    std::vector<std::string> args;
    std::string file, key;
  };
  for (const Case& c : std::vector<Case>{
           {{"5", "5", "30", "--within", "position"}, "merlet-3rpr.toml", "clearance_mm"},
           {{"5", "5", "30", "--within", "orientation"}, "merlet-3rpr.toml", "clearance_deg"},
           {{"10", "-20", "420", "5", "-8", "12", "--within", "position"},
            "hexapod-general.toml",
            "clearance_mm"}}) {
    std::vector<std::string> args{"clearance"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    args.insert(args.end(), {"--manipulator", data + c.file, "--json"});
    const test::RunResult r = runLoci(args);
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const DesignFile design = loadDesignFile(data + c.file);
    const Mechanism& m = *design.mechanism;
    const std::vector<Quantity> names = m.coordinates(*findParametrisation("xyz"));
    PoseVector pose(m.dof()), nearest(m.dof());
    for (int k = 0; k < m.dof(); ++k) {
      pose[k] = j["coordinates"][names[k].name].get<double>();
      nearest[k] = j["nearest"]["coordinates"][names[k].name].get<double>();
    }
    const Parametrisation& xyz = *findParametrisation("xyz");
    EXPECT_LE(std::abs(m.normalisedDetDOmega(m.poseOf(xyz, nearest).pose)), 1e-9) << c.file;
    const double distance = j[c.key].get<double>();
    const int p = m.positionColumns();
    const double measured = c.key == "clearance_mm" ? (nearest - pose).head(p).norm()
                                                    : (nearest - pose).tail(m.dof() - p).norm();
    EXPECT_NEAR(measured, distance, 1e-9 * distance) << c.file;
    EXPECT_TRUE(j["settled"].get<bool>());
    EXPECT_TRUE(j["statement"].is_null());
    EXPECT_GE(j[c.key == "clearance_mm" ? "lower_bound_mm" : "lower_bound_deg"].get<double>(),
              distance - 1e-6);
  }
}

// A hexapod's pose whose search within the orientations does not settle by its work limit (at
// the default 250000 cells: 9.6118° found, 9.1203° certified; docs/poses.md): each limit gives
// what it proved, and a larger one proves more of the same answer.
TEST(ClearanceCli, AWorkLimitSaysWhatIsUndecidedAndALargerOneProvesMore) {
  const std::string data = LOCI_TEST_DATA "/manipulators/";
  const std::vector<std::string> pose{"clearance",
                                      "-40",
                                      "30",
                                      "380",
                                      "20",
                                      "10",
                                      "-30",
                                      "--within",
                                      "orientation",
                                      "--manipulator",
                                      data + "hexapod-general.toml"};
  std::vector<std::string> args = pose;
  args.insert(args.end(), {"--work-limit", "20000"});
  const test::RunResult text = runLoci(args);
  ASSERT_EQ(text.exitStatus, 0) << text.err;
  EXPECT_NE(text.out.find("within        the orientations at this position\n"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("certified     the search stopped at its work limit of 20000 cells: no "
                          "orientation nearer than 6.548883754° is singular, and between that and "
                          "9.611843620° it is undecided"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("clearance     9.611843620°"), std::string::npos) << text.out;
  double previous = 0;
  for (const char* limit : {"2000", "20000"}) {
    args = pose;
    args.insert(args.end(), {"--work-limit", limit, "--json"});
    const test::RunResult r = runLoci(args);
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["settled"].get<bool>()) << limit;
    EXPECT_EQ(j["cells_visited"].get<long>(), std::stol(limit));
    EXPECT_NEAR(j["clearance_deg"].get<double>(), 9.611843620, 1e-9);
    const double lowerBound = j["lower_bound_deg"].get<double>();
    EXPECT_GT(lowerBound, previous) << limit;
    EXPECT_LT(lowerBound, j["clearance_deg"].get<double>()) << limit;
    previous = lowerBound;
  }
  // Stopped before any zero was found: none within where it stopped, not settled, and why.
  const test::RunResult none =
      runLoci({"clearance", "5", "5", "30", "--within", "orientation", "--manipulator",
               data + "merlet-3rpr.toml", "--work-limit", "1", "--json"});
  ASSERT_EQ(none.exitStatus, 0) << none.err;
  const nlohmann::json j = nlohmann::json::parse(none.out);
  EXPECT_TRUE(j["clearance_deg"].is_null());
  EXPECT_FALSE(j["settled"].get<bool>());
  EXPECT_NE(
      j["statement"].get<std::string>().find("(the search stopped at its work limit of 1 cell)"),
      std::string::npos)
      << j["statement"];
}

}  // namespace
}  // namespace loci
