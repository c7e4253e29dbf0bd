/// @file test_clearance.cpp
/// @brief The clearance against independent computations: a brute-force search along dense
/// rays of the rotation-vector ball about the pose (each ray's first sign change of det D_ω,
/// bisected), random samples of the certified ball (all of one sign), the nearest orientation
/// singular and at the stated angle, zero at singular poses, and 1-Lipschitz along a path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "kinematics/clearance.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/rotation.hpp"
#include "kinematics/singularity.hpp"
#include "test_support.hpp"

namespace loci {
namespace {

constexpr double kPi = std::numbers::pi;

/// The rotation vector of r: r = exp([v]×), |v| ≤ π.
Vec3 rotationVectorOf(const Mat3& r) {
  const Eigen::AngleAxisd turn(r);
  return turn.angle() * turn.axis();
}

double normalisedDetAt(const Manipulator& m, const Mat3& r) {
  return normalizedDetDOmega(m, jacobianDOmega(m, r).determinant());
}

/// `count` directions spread evenly over the sphere (a Fibonacci lattice).
std::vector<Vec3> evenDirections(int count) {
  std::vector<Vec3> directions;
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int k = 0; k < count; ++k) {
    const double z = 1 - 2 * (k + 0.5) / count;
    const double rho = std::sqrt(1 - z * z);
    directions.emplace_back(rho * std::cos(golden * k), rho * std::sin(golden * k), z);
  }
  return directions;
}

/// The least, over the rays exp([s u]×) R0 (u in `directions`, s up to π), of the first s where
/// det D_ω changes sign: marched in steps of 0.25°, then bisected. Every such s is a singular
/// orientation, so this bounds the clearance from above, and it approaches it as the rays
/// thicken.
double bruteForceClearance(const Manipulator& m, const Mat3& r0,
                           const std::vector<Vec3>& directions) {
  const double atPose = normalisedDetAt(m, r0);
  const double step = radians(0.25);
  double best = kPi;
  for (const Vec3& u : directions) {
    for (double s = step; s <= std::min(best, kPi) + step; s += step) {
      if ((normalisedDetAt(m, rotationExp(s * u) * r0) > 0) == (atPose > 0)) continue;
      double near = s - step, far = s;
      for (int k = 0; k < 50; ++k) {
        const double middle = 0.5 * (near + far);
        ((normalisedDetAt(m, rotationExp(middle * u) * r0) > 0) == (atPose > 0) ? near : far) =
            middle;
      }
      best = std::min(best, far);
      break;
    }
  }
  return best;
}

struct Case {
  Manipulator manipulator;
  Mat3 rotation;
};

std::vector<Case> cases() {
  const Parametrisation& xyz = *findParametrisation("xyz");
  std::vector<Case> list{
      {paperManipulator(), xyz.orientation(radians(Vec3(30, 130, 230))).rotation},
      {paperManipulator(), Mat3::Identity()},
  };
  for (int k = 0; k < 3; ++k) list.push_back({paperManipulator(), test::randomRotation()});
  for (int k = 0; k < 3; ++k) list.push_back({test::randomManipulator(), test::randomRotation()});
  return list;
}

TEST(Clearance, MatchesABruteForceSearchAlongDenseRays) {
  const std::vector<Vec3> directions = evenDirections(6000);
  for (const Case& c : cases()) {
    const Clearance found = singularityClearance(c.manipulator, c.rotation);
    ASSERT_TRUE(found.found);
    const double brute = bruteForceClearance(c.manipulator, c.rotation, directions);
    // Every ray's zero is singular, so none is nearer than the certified bound ...
    EXPECT_GE(brute, found.lowerBound - 1e-12);
    // ... and the densest rays come within their spacing (about 2.6° of arc) of the nearest.
    EXPECT_LE(brute - found.angle, 1e-3 * std::max(1.0, found.angle))
        << "brute force " << degrees(brute) << "°, clearance " << degrees(found.angle) << "°";
    EXPECT_GE(found.lowerBound, found.angle - 1e-9);
    EXPECT_LE(found.lowerBound, found.angle);
  }
}

TEST(Clearance, TheCertifiedBallHoldsNoSingularOrientation) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const Case& c : cases()) {
    const Clearance found = singularityClearance(c.manipulator, c.rotation);
    const bool positive = normalisedDetAt(c.manipulator, c.rotation) > 0;
    int samples = 0, wrongSign = 0;
    while (samples < 40000) {
      const Vec3 r(unit(test::rng()), unit(test::rng()), unit(test::rng()));
      if (r.norm() > 1) continue;
      ++samples;
      // Denser towards the sphere, where a missed sheet would be.
      const Vec3 point = found.lowerBound * std::cbrt(std::cbrt(r.norm())) * r.normalized();
      wrongSign +=
          (normalisedDetAt(c.manipulator, rotationExp(point) * c.rotation) > 0) != positive;
    }
    EXPECT_EQ(wrongSign, 0);
  }
}

TEST(Clearance, TheNearestOrientationIsSingularAtTheStatedAngle) {
  for (const Case& c : cases()) {
    const Clearance found = singularityClearance(c.manipulator, c.rotation);
    EXPECT_LE(std::abs(normalisedDetAt(c.manipulator, found.nearest)), 1e-12);
    EXPECT_NEAR(test::angleBetween(c.rotation, found.nearest), found.angle, 1e-12);
    // A local minimum of the distance: the turn to it is along the surface's normal, the
    // gradient of det D_ω in ω (central differences, so independently of the search).
    const Vec3 turn = rotationVectorOf(found.nearest * c.rotation.transpose());
    Vec3 gradient;
    for (int j = 0; j < 3; ++j) {
      const Vec3 h = 1e-6 * Vec3::Unit(j);
      gradient[j] = normalisedDetAt(c.manipulator, rotationExp(h) * found.nearest) -
                    normalisedDetAt(c.manipulator, rotationExp(-h) * found.nearest);
    }
    EXPECT_LE(turn.normalized().cross(gradient.normalized()).norm(), 1e-6);
  }
}

TEST(Clearance, IsZeroAtASingularPoseAndTheDistanceJustOffIt) {
  const Manipulator m = paperManipulator();
  const Mat3 start = findParametrisation("xyz")->orientation(radians(Vec3(30, 130, 230))).rotation;
  const Clearance first = singularityClearance(m, start);
  const Clearance atSingular = singularityClearance(m, first.nearest);
  EXPECT_TRUE(atSingular.found);
  EXPECT_EQ(atSingular.angle, 0.0);
  // Back from the nearest point towards the pose by 1e-6 rad: the clearance is 1e-6 rad.
  const Vec3 away = rotationVectorOf(start * first.nearest.transpose()).normalized();
  const Clearance justOff = singularityClearance(m, rotationExp(1e-6 * away) * first.nearest);
  EXPECT_NEAR(justOff.angle, 1e-6, 1e-11);
}

TEST(Clearance, IsOneLipschitzAlongAPath) {
  const Manipulator m = paperManipulator();
  const Parametrisation& xyz = *findParametrisation("xyz");
  Mat3 previous = xyz.orientation(radians(Vec3(0, 0, 0))).rotation;
  double previousClearance = singularityClearance(m, previous).angle;
  for (int k = 1; k <= 120; ++k) {
    const Mat3 r = xyz.orientation(radians(Vec3(3 * k, 1.5 * k, -2 * k))).rotation;
    const double clearance = singularityClearance(m, r).angle;
    EXPECT_LE(std::abs(clearance - previousClearance), test::angleBetween(r, previous) + 1e-9)
        << "step " << k;
    previous = r;
    previousClearance = clearance;
  }
}

TEST(Clearance, IsZeroEverywhereForADesignWithAPointAtTheJoint) {
  Manipulator m = paperManipulator();
  m.platform[1] = Vec3::Zero();  // det D_ω ≡ 0
  const Clearance c = singularityClearance(m, test::randomRotation());
  EXPECT_TRUE(c.found);
  EXPECT_EQ(c.angle, 0.0);
}

}  // namespace
}  // namespace loci
