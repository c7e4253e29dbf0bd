/// @file test_geometry_check.cpp
/// @brief Degenerate designs are told apart from sound ones, each with the reason.
#include <gtest/gtest.h>

#include "kinematics/geometry_check.hpp"

namespace loci {
namespace {

bool anyContains(const std::vector<std::string>& warnings, const std::string& fragment) {
  for (const std::string& w : warnings)
    if (w.find(fragment) != std::string::npos) return true;
  return false;
}

TEST(GeometryWarnings, ThePapersDesignHasNone) {
  EXPECT_TRUE(geometryWarnings(paperManipulator()).empty());
}

TEST(GeometryWarnings, APointAtTheJointIsSingularEverywhere) {
  Manipulator m = paperManipulator();
  m.platform[1] = Vec3::Zero();
  const auto w = geometryWarnings(m);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(anyContains(w, "B2 is at the joint O")) << w[0];
  EXPECT_TRUE(anyContains(w, "det D_omega is zero at every pose")) << w[0];
}

TEST(GeometryWarnings, EqualDistancesMakeZeroLengthReachable) {
  Manipulator m = paperManipulator();
  m.platform[0] = m.platform[0].normalized() * m.base[0].norm();
  const auto w = geometryWarnings(m);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(anyContains(w, "actuator 1 can reach zero length")) << w[0];
}

// With every A_i on one line through O, the rows 2 A_i × R B_i are all orthogonal to that line:
// det D_ω = 0 at every orientation.
TEST(GeometryWarnings, CollinearBasePointsAreArchitecturallySingular) {
  Manipulator m = paperManipulator();
  m.base = {Vec3(100, 0, 0), Vec3(-200, 0, 0), Vec3(300, 0, 0)};
  const auto w = geometryWarnings(m);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(anyContains(w, "architecturally singular")) << w[0];
}

// A design whose points all lie within 10 mm of O is most likely one written in metres: the
// paper's in metres is warned about, once, and the paper's at 10 mm and more is not.
TEST(GeometryWarnings, ADesignWithinTenMillimetresLooksLikeMetres) {
  Manipulator metres = paperManipulator();
  for (Vec3& p : metres.base) p /= 1000;
  for (Vec3& p : metres.platform) p /= 1000;
  const auto w = geometryWarnings(metres);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0],
            "every |A_i| and |B_i| is under 10 mm (the largest 0.433705 mm): lengths are in mm, "
            "and a design written in metres gives lengths a thousand times too short");
  Manipulator small = paperManipulator();  // its largest point, |A1| = 434 mm, at 10.001 mm
  const double scale = 10.001 / small.base[0].norm();
  for (Vec3& p : small.base) p *= scale;
  for (Vec3& p : small.platform) p *= scale;
  EXPECT_TRUE(geometryWarnings(small).empty());
}

}  // namespace
}  // namespace loci
