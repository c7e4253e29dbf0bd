/// @file test_common_points.cpp
/// @brief Where the three length curves of a plane meet, against forward position: every point
/// found has the three lengths (by inverse position) and is one of `forwardPosition`'s modes, and
/// every mode whose xyz angles (either of the two triples of a rotation) lie in the plane is
/// found — for the check pose's lengths in the planes of figs. 8–10 and for random poses.
#include <gtest/gtest.h>

#include <cmath>

#include "fields/common_points.hpp"
#include "kinematics/forward_position.hpp"
#include "kinematics/inverse_position.hpp"
#include "test_support.hpp"

namespace loci {
namespace {

double wrapped(double degrees) {
  return std::fmod(std::fmod(degrees, 360.0) + 360.0, 360.0);
}

void expectCommonPointsAreTheModesInThePlane(const Vec3& poseDeg, int fixedAxis) {
  const Manipulator m = paperManipulator();
  const Parametrisation& xyz = *findParametrisation("xyz");
  Plane plane;
  plane.fix(fixedAxis, poseDeg[fixedAxis]);
  const Vec3 lengths = actuatorLengths(m, xyz.orientation(radians(poseDeg)).rotation);
  const std::vector<Vec2> points = lengthCommonPoints(samplePlane(m, xyz, plane), m, xyz, lengths);
  const std::vector<AssemblyMode> modes = forwardPosition(m, lengths);

  for (const Vec2& uv : points) {
    const Mat3 r = xyz.orientation(radians(plane.angles(uv[0], uv[1]))).rotation;
    EXPECT_LT((actuatorLengths(m, r) - lengths).cwiseAbs().maxCoeff(), 1e-6);
    double nearest = 10;
    for (const AssemblyMode& mode : modes)
      nearest = std::min(nearest, test::angleBetween(r, mode.rotation));
    EXPECT_LT(nearest, 1e-6);
  }
  int inPlane = 0;
  for (const AssemblyMode& mode : modes) {
    const Vec3 q = degrees(xyz.coordinatesOf(mode.rotation));
    for (const Vec3& triple : {q, Vec3(q[0] + 180, 180 - q[1], q[2] + 180)}) {
      const double off = std::abs(wrapped(triple[fixedAxis] - plane.fixedValue() + 180) - 180);
      if (off > 1e-6) continue;
      ++inPlane;
      const Vec2 uv(wrapped(triple[plane.uAxis()]), wrapped(triple[plane.vAxis()]));
      const bool found = std::any_of(points.begin(), points.end(), [&](const Vec2& p) {
        return std::abs(wrapped(p[0] - uv[0] + 180) - 180) < 1e-5 &&
               std::abs(wrapped(p[1] - uv[1] + 180) - 180) < 1e-5;
      });
      EXPECT_TRUE(found) << "mode at (" << triple.transpose() << ") in the plane, not found";
    }
  }
  EXPECT_GE(inPlane, 1);  // the pose itself
}

TEST(CommonPoints, AreTheModesInThePlanesOfFigures8To10) {
  for (int axis = 0; axis < 3; ++axis)
    expectCommonPointsAreTheModesInThePlane(Vec3(30, 130, 230), axis);
}

TEST(CommonPoints, AreTheModesInThePlaneOfRandomPoses) {
  for (int k = 0; k < 6; ++k)
    expectCommonPointsAreTheModesInThePlane(test::randomAnglesDeg(), k % 3);
}

}  // namespace
}  // namespace loci
