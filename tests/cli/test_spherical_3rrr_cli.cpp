/// @file test_spherical_3rrr_cli.cpp
/// @brief `loci pose`, `loci fk`, `loci clearance` and `loci path` of spherical 3-RRR designs, as
/// a user runs them: working modes, actuator angles, poses out of reach, the forward kinematics
/// back to a pose, the clearance to either type of singularity, paths that leave the reach.
#include <gtest/gtest.h>

#include <unistd.h>
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kinematics/types.hpp"
#include "run_loci.hpp"

namespace loci {
namespace {

using test::runLoci;
const std::string kData = LOCI_TEST_DATA "/manipulators/";
const std::string kGeneral = kData + "spherical-3rrr-general.toml";

nlohmann::json poseJson(const std::vector<std::string>& arguments) {
  std::vector<std::string> all{"pose"};
  all.insert(all.end(), arguments.begin(), arguments.end());
  all.push_back("--json");
  const test::RunResult r = runLoci(all);
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

// The Agile Eye at its home orientation: in "---" every actuator is at 0° (w_i = w0_i) and
// det D_ω = −1; --all-modes lists the eight modes in order, "+++" with every angle at 180°.
TEST(Spherical3RrrCli, TheAgileEyeAtHomeInEveryWorkingMode) {
  const nlohmann::json minus =
      poseJson({"0", "0", "0", "--manipulator", kData + "agile-eye.toml", "--working-mode", "---"});
  EXPECT_EQ(minus["mechanism"], "spherical-3rrr");
  EXPECT_EQ(minus["working_mode"], "---");
  EXPECT_TRUE(minus["reachable"].get<bool>());
  EXPECT_FALSE(minus.contains("lengths"));  // its actuators are angles
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(minus["actuators"][i].get<double>(), 0, 1e-12);
  EXPECT_NEAR(minus["det_D_omega"].get<double>(), -1, 1e-15);
  EXPECT_NEAR(minus["det_C"].get<double>(), -1, 1e-15);
  EXPECT_EQ(minus["convention"], "xyz");
  const nlohmann::json all =
      poseJson({"0", "0", "0", "--manipulator", kData + "agile-eye.toml", "--all-modes"});
  EXPECT_EQ(all["working_mode"], "+++");
  ASSERT_EQ(all["working_modes"].size(), 8u);
  const std::vector<std::string> order{"+++", "++-", "+-+", "+--", "-++", "-+-", "--+", "---"};
  for (std::size_t n = 0; n < 8; ++n) {
    const nlohmann::json& mode = all["working_modes"][n];
    EXPECT_EQ(mode["working_mode"], order[n]);
    for (int i = 0; i < 3; ++i)  // '+': 180°, '-': 0°
      EXPECT_NEAR(std::abs(mode["actuators"][i].get<double>()), order[n][i] == '+' ? 180 : 0,
                  1e-12);
    // det C · det D_ω = r11 r22 r33 + r13 r21 r32 = 1 in every mode.
    EXPECT_NEAR(mode["det_C"].get<double>() * mode["det_D_omega"].get<double>(), 1, 1e-15);
  }
  const test::RunResult text =
      runLoci({"pose", "0", "0", "0", "--manipulator", kData + "agile-eye.toml", "--all-modes"});
  EXPECT_NE(text.out.find("working mode  +++  (character i for leg i: + where (u_i × w_i) · v_i "
                          "> 0)"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("actuators     a1 =  180.000000°  a2 =  180.000000°  a3 =  180.000000°"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("  ---  a1 =    0.000000°  a2 =    0.000000°  a3 =    0.000000°"),
            std::string::npos)
      << text.out;
}

// An orientation the general design cannot reach (a half-turn about z: the angle from u_i to v_i
// beyond α1_i + α2 for every leg): said in words, null in JSON, empty in CSV, never NaN.
TEST(Spherical3RrrCli, APoseOutOfReachIsSaidSoAndNeverNaN) {
  const test::RunResult text = runLoci({"pose", "0", "0", "180", "--manipulator", kGeneral});
  ASSERT_EQ(text.exitStatus, 0) << text.err;
  EXPECT_NE(text.out.find("reach         out of reach: legs 1, 2 and 3 cannot close"),
            std::string::npos)
      << text.out;
  EXPECT_EQ(text.out.find("nan"), std::string::npos) << text.out;
  const nlohmann::json j = poseJson({"0", "0", "180", "--manipulator", kGeneral});
  EXPECT_FALSE(j["reachable"].get<bool>());
  for (const char* key : {"det_D_omega", "det_C", "det_D", "C", "D_omega", "condition_number",
                          "singularity", "det_D_omega_normalised"})
    EXPECT_TRUE(j[key].is_null()) << key;
  EXPECT_TRUE(j["actuators"][0].is_null());
  EXPECT_NEAR(j["rotation"][0][0].get<double>(), -1, 1e-15);  // the pose itself is given
  const test::RunResult csv = runLoci({"pose", "-", "--manipulator", kGeneral}, 0, 0, {},
                                      LOCI_TEST_DATA "/poses/spherical-3rrr-reach.csv");
  ASSERT_EQ(csv.exitStatus, 0) << csv.err;
  EXPECT_EQ(csv.out.find("nan"), std::string::npos) << csv.out;
  EXPECT_NE(csv.out.find("\n0,0,180,+++,,,,,,,,1,,out of reach,false,"), std::string::npos)
      << csv.out;
  EXPECT_NE(csv.out.find("\n10,20,30,+++,-97.7158455231"), std::string::npos) << csv.out;
}

// The actuators of a pose, in each working mode, lead back to it through `loci fk`, which says
// each mode's working mode; --working-mode keeps that mode's assembly modes alone.
TEST(Spherical3RrrCli, ForwardKinematicsGivesThePoseBackInItsWorkingMode) {
  for (const std::string mode : {"+++", "-+-", "+--"}) {
    const nlohmann::json pose =
        poseJson({"10", "20", "30", "--manipulator", kGeneral, "--working-mode", mode});
    std::vector<std::string> arguments{"fk"};
    for (int i = 0; i < 3; ++i) {
      char typed[64];
      std::snprintf(typed, sizeof typed, "%.17g", pose["actuators"][i].get<double>());
      arguments.push_back(typed);
    }
    for (const char* more : {"--manipulator", kGeneral.c_str(), "--json"})
      arguments.push_back(more);
    const test::RunResult r = runLoci(arguments);
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    const nlohmann::json fk = nlohmann::json::parse(r.out);
    int found = 0;
    for (const nlohmann::json& m : fk["modes"]) {
      EXPECT_LE(m["residual_deg"].get<double>(), 1e-9);
      // Each mode's clearance in its working mode, certified down to its lower bound.
      ASSERT_TRUE(m["clearance_deg"].is_number()) << m.dump();
      EXPECT_LE(m["clearance_lower_bound_deg"].get<double>(), m["clearance_deg"].get<double>());
      EXPECT_GE(m["clearance_lower_bound_deg"].get<double>(), 0);
      const auto& q = m["coordinates"];
      if (std::abs(q["theta1"].get<double>() - 10) < 1e-7 &&
          std::abs(q["theta2"].get<double>() - 20) < 1e-7 &&
          std::abs(q["theta3"].get<double>() - 30) < 1e-7) {
        ++found;
        EXPECT_EQ(m["working_mode"], mode);
      }
    }
    EXPECT_EQ(found, 1) << mode << ": " << r.out;
    arguments.insert(arguments.end(), {"--working-mode", mode});
    const nlohmann::json only = nlohmann::json::parse(runLoci(arguments).out);
    ASSERT_GE(only["modes"].size(), 1u);
    for (const nlohmann::json& m : only["modes"]) EXPECT_EQ(m["working_mode"], mode);
  }
}

// The Agile Eye's plane rendered with --data: its singular points are in the .vtp as vertex cells
// (representation 2) before the lines, 12 of det D_ω's and 12 of det C's, each singular by the
// closed form; the CSV has no "nan" (a free leg's angle is left empty); the PNG's provenance
// names the working mode.
TEST(Spherical3RrrCli, TheAgileEyesPointsAreInTheDataFiles) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("loci-3rrr-" + std::to_string(getpid()));
  std::filesystem::remove_all(out);
  const test::RunResult r = runLoci({"render", std::string(LOCI_SCENES) + "/agile-eye-plane.toml",
                                     "-o", out.string(), "--data", out.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((out / "agile-eye-plane.vtp").c_str());
  reader->Update();
  vtkPolyData* c = reader->GetOutput();
  ASSERT_EQ(c->GetNumberOfVerts(), 24);
  vtkDataArray* kinds = c->GetCellData()->GetArray("representation");
  vtkDataArray* fields = c->GetCellData()->GetArray("field");
  int typeII = 0, typeI = 0;
  for (vtkIdType cell = 0; cell < 24; ++cell) {
    EXPECT_EQ(kinds->GetTuple1(cell), 2);
    const int field = static_cast<int>(fields->GetTuple1(cell));
    typeII += field == 1;  // det_D_omega
    typeI += field == 7;   // det_C
    double x[3];
    c->GetPoint(c->GetCell(cell)->GetPointId(0), x);
    const Mat3 rotation = (Eigen::AngleAxisd(x[1] * M_PI / 180, Vec3::UnitZ()) *
                           Eigen::AngleAxisd(30 * M_PI / 180, Vec3::UnitY()) *
                           Eigen::AngleAxisd(x[0] * M_PI / 180, Vec3::UnitX()))
                              .toRotationMatrix();
    const Mat3& q = rotation;
    EXPECT_LE(std::abs(q(0, 0) * q(1, 1) * q(2, 2) + q(0, 2) * q(1, 0) * q(2, 1)), 1e-9);
  }
  EXPECT_EQ(typeII, 12);
  EXPECT_EQ(typeI, 12);
  const std::string csv = test::readFile(out / "agile-eye-plane.csv");
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.rfind("curve,field,level,u,v,a1,a2,a3,representation\n", 0), 0u)
      << csv.substr(0, 80);  // the actuators as the family names them
  EXPECT_NE(csv.find(",2\n"), std::string::npos) << "no touch points in the CSV";
  const test::RunResult info = runLoci({"info", (out / "agile-eye-plane.png").string()});
  EXPECT_NE(info.out.find("loci.working_mode"), std::string::npos) << info.out;
  std::filesystem::remove_all(out);
}

// A bad working mode, or one for a family that has none: exit 2, naming the option.
TEST(Spherical3RrrCli, BadWorkingModesAreRefusedByName) {
  const test::RunResult three =
      runLoci({"pose", "1", "2", "3", "--manipulator", kGeneral, "--working-mode", "++"});
  EXPECT_EQ(three.exitStatus, 2);
  EXPECT_EQ(three.err,
            "loci: --working-mode: working mode \"++\": expected three characters, each '+' or "
            "'-', one a leg (\"+++\" … \"---\"; '+' where (u_i x w_i) . v_i > 0)\n");
  const test::RunResult paper = runLoci({"pose", "1", "2", "3", "--working-mode", "+++"});
  EXPECT_EQ(paper.exitStatus, 2);
  EXPECT_NE(paper.err.find("a spherical-3ups design has one working mode"), std::string::npos)
      << paper.err;
  const test::RunResult planar =
      runLoci({"pose", "1", "2", "3", "--manipulator", kData + "merlet-3rpr.toml", "--all-modes"});
  EXPECT_EQ(planar.exitStatus, 2);
  EXPECT_EQ(planar.err,
            "loci: --all-modes: a planar-3rpr design has one working mode (each leg's inverse "
            "kinematics has one solution)\n");
}

nlohmann::json jsonOf(const std::vector<std::string>& arguments, int status = 0) {
  const test::RunResult r = runLoci(arguments);
  EXPECT_EQ(r.exitStatus, status) << r.err;
  return nlohmann::json::parse(r.out);
}

// The Agile Eye's clearance is the angle to its six curves (some v_i = ±u_i; at (10°, 20°, 30°)
// in xyz angles, computed here from the rotation), in every working mode, settled, type I with
// its leg; the nearest pose has that leg free. A general design's says which type is nearest.
TEST(Spherical3RrrCli, TheClearanceSaysWhichSingularityIsNearest) {
  const Mat3 r = (Eigen::AngleAxisd(10 * M_PI / 180, Vec3::UnitX()) *
                  Eigen::AngleAxisd(20 * M_PI / 180, Vec3::UnitY()) *
                  Eigen::AngleAxisd(30 * M_PI / 180, Vec3::UnitZ()))
                     .toRotationMatrix();
  const Vec3 u[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  const Vec3 v0[3] = {Vec3::UnitY(), Vec3::UnitZ(), Vec3::UnitX()};
  double least = 180;
  int leg = 0;
  for (int i = 0; i < 3; ++i) {
    const double psi = std::acos(u[i].dot(r * v0[i])) * 180 / M_PI;
    if (std::min(psi, 180 - psi) < least) {
      least = std::min(psi, 180 - psi);
      leg = i + 1;
    }
  }
  for (const std::string mode : {"+++", "-+-", "---"}) {
    const nlohmann::json c = jsonOf({"clearance", "10", "20", "30", "--manipulator",
                                     kData + "agile-eye.toml", "--working-mode", mode, "--json"});
    EXPECT_EQ(c["working_mode"], mode);
    EXPECT_NEAR(c["clearance_deg"].get<double>(), least, 1e-9);
    EXPECT_TRUE(c["settled"].get<bool>());
    EXPECT_EQ(c["nearest"]["singularity"], "type I");
    EXPECT_EQ(c["nearest"]["leg"], leg);
    EXPECT_NEAR(c["nearest"]["det_C"].get<double>(), 0, 1e-12);
  }
  const test::RunResult text =
      runLoci({"clearance", "10", "20", "30", "--manipulator", kGeneral, "--work-limit", "20000"});
  ASSERT_EQ(text.exitStatus, 0) << text.err;
  EXPECT_NE(text.out.find("working mode  +++\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("on the boundary of working mode +++'s reach, where leg 1 is stretched "
                          "out or folded (type I)"),
            std::string::npos)
      << text.out;
  const test::RunResult out = runLoci({"clearance", "0", "0", "180", "--manipulator", kGeneral});
  EXPECT_EQ(out.exitStatus, 2);
  EXPECT_NE(out.err.find("clearance: the pose is out of reach of working mode +++"),
            std::string::npos)
      << out.err;
}

// A path through an Agile Eye curve at its middle row is reported there, as a touch of type I and
// II on leg 1 (exit 1); a general design's path that leaves the reach and comes back says both
// events and the stretch out of reach between them, type II crossings within reach beside them.
TEST(Spherical3RrrCli, APathSaysWhereItMeetsEitherTypeAndLeavesTheReach) {
  const nlohmann::json eye = jsonOf({"path", LOCI_TEST_DATA "/paths/agile-eye-through-a-curve.csv",
                                     "--manipulator", kData + "agile-eye.toml", "--json"},
                                    1);
  ASSERT_EQ(eye["crossings"].size(), 1u) << eye.dump();
  EXPECT_NEAR(eye["crossings"][0]["t"].get<double>(), 1.5, 1e-9);
  EXPECT_TRUE(eye["crossings"][0]["touch"].get<bool>());
  EXPECT_EQ(eye["crossings"][0]["singularity"], "type I and II");
  EXPECT_EQ(eye["crossings"][0]["leg"], 1);
  EXPECT_TRUE(eye["out_of_reach"].empty());
  const nlohmann::json general =
      jsonOf({"path", LOCI_TEST_DATA "/paths/spherical-3rrr-out-of-reach.csv", "--manipulator",
              kGeneral, "--working-mode", "-+-", "--json"},
             1);
  EXPECT_EQ(general["working_mode"], "-+-");
  std::vector<std::string> kinds;
  for (const nlohmann::json& c : general["crossings"]) kinds.push_back(c["singularity"]);
  EXPECT_EQ(kinds, (std::vector<std::string>{"type II", "type I", "type I", "type II"}));
  ASSERT_EQ(general["out_of_reach"].size(), 1u);
  EXPECT_NEAR(general["out_of_reach"][0][0].get<double>(),
              general["crossings"][1]["t"].get<double>(), 0);
  EXPECT_NEAR(general["out_of_reach"][0][1].get<double>(),
              general["crossings"][2]["t"].get<double>(), 0);
  const test::RunResult text =
      runLoci({"path", LOCI_TEST_DATA "/paths/spherical-3rrr-out-of-reach.csv", "--manipulator",
               kGeneral, "--working-mode", "-+-"});
  EXPECT_EQ(text.exitStatus, 1);
  EXPECT_NE(text.out.find("(type I: leg 1 at the boundary of its reach)"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("out of reach  t = 0.617563881 to 1.225350338: working mode -+- cannot "
                          "reach these poses"),
            std::string::npos)
      << text.out;
  // A path out of reach throughout crosses nothing, and is not clear: it is out of reach.
  const test::RunResult away =
      runLoci({"path", LOCI_TEST_DATA "/paths/spherical-3rrr-out-of-reach-throughout.csv",
               "--manipulator", kGeneral});
  EXPECT_EQ(away.exitStatus, 1);
  EXPECT_NE(away.out.find("crossings     0 of"), std::string::npos) << away.out;
  EXPECT_NE(away.out.find("out of reach  t = 0.000000000 to 1.000000000"), std::string::npos)
      << away.out;
  EXPECT_NE(away.out.find("not clear     the path is out of the working mode's reach\n"),
            std::string::npos)
      << away.out;
}

// A path of actuator angles (t,a1,a2,a3): the assembly mode asked is followed along it. The third
// of the first row's four (as `loci fk` numbers them) is the pose whose angles the file holds: it
// passes det D_ω = 0 near θ1 = −35.5° and ends at the last pose, (−30°, −60°, −180°), written
// (150°, 240°, 0°); the first, in working mode -++, reaches leg 3's boundary of reach and goes
// on in -+-.
TEST(Spherical3RrrCli, APathOfActuatorAnglesFollowsAnAssemblyMode) {
  const std::string file = LOCI_TEST_DATA "/paths/spherical-3rrr-actuators.csv";
  const nlohmann::json through = jsonOf(
      {"path", file, "--manipulator", kGeneral, "--convention", "zyx", "--mode", "3", "--json"}, 1);
  EXPECT_EQ(through["modes_at_start"], 4);
  EXPECT_EQ(through["rows_followed"], 21);
  ASSERT_EQ(through["events"].size(), 1u) << through.dump();
  EXPECT_EQ(through["events"][0]["event"], "type II");
  EXPECT_NEAR(through["events"][0]["coordinates"]["theta1"].get<double>(), 324.5, 0.1);
  EXPECT_NEAR(through["end"]["theta1"].get<double>(), 150, 1e-6);
  EXPECT_NEAR(through["end"]["theta2"].get<double>(), 240, 1e-6);
  EXPECT_NEAR(std::remainder(through["end"]["theta3"].get<double>(), 360), 0, 1e-6);
  EXPECT_EQ(through["working_mode_at_start"], "---");
  EXPECT_EQ(through["clear"], false);
  const nlohmann::json typeI =
      jsonOf({"path", file, "--manipulator", kGeneral, "--working-mode", "-++", "--json"}, 1);
  EXPECT_EQ(typeI["modes_at_start"], 1);
  ASSERT_EQ(typeI["events"].size(), 1u) << typeI.dump();
  EXPECT_EQ(typeI["events"][0]["event"], "type I");
  EXPECT_EQ(typeI["events"][0]["leg"], 3);
  EXPECT_EQ(typeI["events"][0]["working_mode"], "-+-");
  EXPECT_EQ(typeI["working_mode_at_end"], "-+-");
  const test::RunResult text =
      runLoci({"path", file, "--manipulator", kGeneral, "--working-mode", "-++"});
  EXPECT_EQ(text.exitStatus, 1);
  EXPECT_NE(text.out.find("mode          1 of the 1 assembly modes at the first row in working "
                          "mode -++"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("type I at leg 3 ("), std::string::npos) << text.out;
  // No fifth mode.
  const test::RunResult fifth = runLoci({"path", file, "--manipulator", kGeneral, "--mode", "5"});
  EXPECT_EQ(fifth.exitStatus, 2);
  EXPECT_NE(fifth.err.find("--mode 5: the first row of " + file + " has 4 assembly modes"),
            std::string::npos)
      << fifth.err;
}

}  // namespace
}  // namespace loci
