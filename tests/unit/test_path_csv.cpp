/// @file test_path_csv.cpp
/// @brief Path CSV files as people write them: spaces, CRLF line ends, comments and blank lines,
/// the headers of other conventions and of lengths, the values read exactly. (The refusals are
/// in tests/bad/paths/, with their messages.)
#include <gtest/gtest.h>

#include <sstream>

#include "io/input_error.hpp"
#include "io/path_csv.hpp"
#include "kinematics/families/planar_3rpr.hpp"
#include "kinematics/families/spherical_3rrr.hpp"

namespace loci {
namespace {

PathFile parse(const std::string& text, const char* convention = "xyz") {
  std::istringstream in(text);
  return parsePathCsv(in, "path.csv", *findParametrisation(convention));
}

TEST(PathCsv, ReadsCoordinatesWithSpacesCommentsBlankLinesAndCrlf) {
  const PathFile f = parse(
      "# a planned motion\r\n t , theta1,theta2 ,theta3\r\n\r\n0, 30, 130, 230\r\n# halfway\r\n"
      "0.5,31.25,131,-1e1\r\n  \r\n2,1e2,0,370");
  EXPECT_EQ(f.columns, PathColumns::Coordinates);
  ASSERT_EQ(f.rows.size(), 3u);
  EXPECT_EQ(f.rows[1].t, 0.5);
  EXPECT_EQ(f.rows[1].values, Vec3(31.25, 131, -10));
  EXPECT_EQ(f.rows[2].t, 2.0);
  EXPECT_EQ(f.rows[2].values, Vec3(100, 0, 370));
}

TEST(PathCsv, ReadsLengthsAndTheHeadersOfOtherConventions) {
  EXPECT_EQ(parse("t,L1,L2,L3\n0,400,233,667\n1,401,234,668\n").columns, PathColumns::Lengths);
  // a1, a2, a3 name every family's actuators: the paper's lengths too.
  EXPECT_EQ(parse("t,a1,a2,a3\n0,400,233,667\n1,401,234,668\n").columns, PathColumns::Lengths);
  EXPECT_EQ(parse("t,r1,r2,r3\n0,1,2,3\n1,2,3,4\n", "rotvec").rows.size(), 2u);
  EXPECT_EQ(parse("t,phi,theta,sigma\n0,1,2,3\n1,2,3,4\n", "tilt-torsion").rows.size(), 2u);
  // A header is that of the convention given, not of another.
  EXPECT_THROW(parse("t,r1,r2,r3\n0,1,2,3\n1,2,3,4\n", "xyz"), InputError);
}

// A design of another family: its actuators by their names (a 3-RRR's a1 … a3, in degrees and of
// either sign; a 3-RPR's L1 … L3, lengths > 0, or a1 … a3), or its coordinates.
TEST(PathCsv, ReadsTheActuatorsOfEveryFamily) {
  const auto parsePose = [](const std::string& text, const Mechanism& m,
                            const char* convention = "zyx") {
    std::istringstream in(text);
    return parsePosePathCsv(in, "path.csv", m, *findParametrisation(convention));
  };
  const auto rrr = makeSpherical3Rrr(agileEyeDesign());
  const PosePathFile angles = parsePose("t,a1,a2,a3\n0,-90,10,200\n1,-80,20,210\n", *rrr);
  EXPECT_EQ(angles.columns, PathColumns::Actuators);
  EXPECT_EQ(angles.rows[0].coordinates[0], -90);
  EXPECT_EQ(parsePose("t,theta1,theta2,theta3\n0,1,2,3\n1,2,3,4\n", *rrr).columns,
            PathColumns::Coordinates);
  // Actuator angles are no rotation vector, whatever the convention: no bound of a turn on them.
  EXPECT_EQ(parsePose("t,a1,a2,a3\n0,300,200,100\n1,301,201,101\n", *rrr, "rotvec").columns,
            PathColumns::Actuators);
  EXPECT_THROW(parsePose("t,r1,r2,r3\n0,300,200,100\n1,301,201,101\n", *rrr, "rotvec"), InputError);
  const auto rpr = makePlanar3Rpr({{Vec3(0, 0, 0), Vec3(100, 0, 0), Vec3(0, 100, 0)},
                                   {Vec3(-10, -10, 0), Vec3(10, -10, 0), Vec3(0, 10, 0)},
                                   10});
  EXPECT_EQ(parsePose("t,L1,L2,L3\n0,400,233,667\n1,401,234,668\n", *rpr).columns,
            PathColumns::Actuators);
  EXPECT_EQ(parsePose("t,a1,a2,a3\n0,400,233,667\n1,401,234,668\n", *rpr).columns,
            PathColumns::Actuators);
  EXPECT_THROW(parsePose("t,a1,a2,a3\n0,-400,233,667\n1,401,234,668\n", *rpr), InputError);
}

// A header of another convention's coordinates names the convention it looks like, from the
// table of parametrisations.
TEST(PathCsv, AHeaderOfAnotherConventionSaysWhichItLooksLike) {
  const auto message = [&](const std::string& text, const char* convention) {
    try {
      parse(text, convention);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("t,phi,theta,sigma\n0,1,2,3\n1,2,3,4\n", "xyz"),
            "path.csv:1: the header 't,phi,theta,sigma' is neither 't,theta1,theta2,theta3' "
            "(coordinates of convention xyz, degrees) nor 't,L1,L2,L3' or 't,a1,a2,a3' (lengths, "
            "mm); it looks like --convention tilt-torsion");
  EXPECT_NE(message("t,r1,r2,r3\n0,1,2,3\n1,2,3,4\n", "zyx")
                .find("; it looks like --convention "
                      "rotvec"),
            std::string::npos);
  EXPECT_NE(message("t,theta1,theta2,theta3\n0,1,2,3\n1,2,3,4\n", "rotvec")
                .find("; it looks like --convention xyz (or any of the 23 other conventions "
                      "with coordinates theta1,theta2,theta3)"),
            std::string::npos);
  EXPECT_EQ(message("t,a,b,c\n0,1,2,3\n1,2,3,4\n", "xyz").find("looks like"), std::string::npos);
}

TEST(PathCsv, NamesTheFileAndLineOfWhatItRefuses) {
  try {
    parse("t,theta1,theta2,theta3\n\n# note\n0,1,2,3\n1,2,x,4\n");
    FAIL() << "accepted a text value";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "path.csv:5: theta2 'x': not a number");
  }
}

}  // namespace
}  // namespace loci
