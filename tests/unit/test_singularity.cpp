/// @file test_singularity.cpp
/// @brief Classification into none / type I / type II / type III, and the representation
/// singularity of the Euler angles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <utility>
#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/pose.hpp"
#include "kinematics/singularity.hpp"
#include "test_support.hpp"

namespace loci {
namespace {

double detDOmegaAt(const Manipulator& m, const Vec3& anglesDeg) {
  return analysePose(m, defaultParametrisation(), anglesDeg).detDOmega;
}

/// A zero of det D_ω on the segment θ3 ∈ [lo, hi] at fixed θ1, θ2, by bisection (degrees).
Vec3 typeIIPose(const Manipulator& m, double theta1, double theta2, double lo, double hi) {
  double fLo = detDOmegaAt(m, Vec3(theta1, theta2, lo));
  EXPECT_LT(fLo * detDOmegaAt(m, Vec3(theta1, theta2, hi)), 0) << "no sign change to bisect";
  for (int k = 0; k < 200 && hi - lo > 1e-13; ++k) {
    const double mid = 0.5 * (lo + hi);
    const double fMid = detDOmegaAt(m, Vec3(theta1, theta2, mid));
    if ((fMid < 0) == (fLo < 0)) {
      lo = mid;
      fLo = fMid;
    } else {
      hi = mid;
    }
  }
  return Vec3(theta1, theta2, 0.5 * (lo + hi));
}

TEST(Singularity, NamesAreThePapersTypes) {
  EXPECT_EQ(toString(Singularity::None), "none");
  EXPECT_EQ(toString(Singularity::TypeI), "type I");
  EXPECT_EQ(toString(Singularity::TypeII), "type II");
  EXPECT_EQ(toString(Singularity::TypeIII), "type III");
}

TEST(Singularity, ThePapersCheckPoseIsRegular) {
  const PoseAnalysis p =
      analysePose(paperManipulator(), defaultParametrisation(), Vec3(30, 130, 230));
  EXPECT_EQ(p.singularity, Singularity::None);
  EXPECT_FALSE(p.representationSingular);
  EXPECT_GT(std::abs(normalizedDetDOmega(paperManipulator(), p.detDOmega)), 1e-3);
  // L2 / (|A2| + |B2|), |A2|² = 60² + 210² + 330², |B2|² = 240² + 30² + 240²
  EXPECT_NEAR(normalizedMinLength(paperManipulator(), p.lengths),
              233.9549 / (std::sqrt(156600.0) + std::sqrt(116100.0)), 1e-6);
}

// At L_i = 0, R B_i = A_i, so row i of D_ω, 2 A_i × R B_i, vanishes too: type III.
TEST(Singularity, ZeroLengthIsTypeIII) {
  Manipulator m = paperManipulator();
  const Vec3 angles(10, 20, 30);
  const Mat3 r = orientation(defaultParametrisation(), radians(angles)).rotation;
  m.platform[2] = r.transpose() * m.base[2];
  const PoseAnalysis p = analysePose(m, defaultParametrisation(), angles);
  EXPECT_NEAR(p.lengths[2], 0.0, 1e-12);
  EXPECT_NEAR(p.detC, 0.0, 1e-6);
  EXPECT_EQ(p.singularity, Singularity::TypeIII);
}

TEST(Singularity, TypeIWhenOnlyTheLengthIsWithinTolerance) {
  const Manipulator m = paperManipulator();
  const PoseAnalysis p = analysePose(m, defaultParametrisation(), Vec3(30, 130, 230));
  // min L_i / (|A_i| + |B_i|) = 0.3177 here: within 0.5, outside 0.3.
  EXPECT_EQ(classifySingularity(m, p.lengths, p.detDOmega, {.length = 0.5, .determinant = 0}),
            Singularity::TypeI);
  EXPECT_EQ(classifySingularity(m, p.lengths, p.detDOmega, {.length = 0.3, .determinant = 0}),
            Singularity::None);
}

TEST(Singularity, OnTheLocusIsTypeIIAndAwayFromItIsNot) {
  const Manipulator m = paperManipulator();
  // det D_ω changes sign along θ3 at θ1 = 60°, θ2 = 45°, between 0° and 360°; find a bracket.
  double lo = 0;
  while (detDOmegaAt(m, Vec3(60, 45, lo)) * detDOmegaAt(m, Vec3(60, 45, lo + 1)) > 0) lo += 1;
  ASSERT_LT(lo, 360);
  const Vec3 onLocus = typeIIPose(m, 60, 45, lo, lo + 1);
  const PoseAnalysis p = analysePose(m, defaultParametrisation(), onLocus);
  EXPECT_EQ(p.singularity, Singularity::TypeII);
  EXPECT_LT(std::abs(normalizedDetDOmega(m, p.detDOmega)), 1e-12);
  EXPECT_GT(p.conditionNumber, 1e9);

  const PoseAnalysis off = analysePose(m, defaultParametrisation(), onLocus + Vec3(0, 0, 0.5));
  EXPECT_EQ(off.singularity, Singularity::None);
}

// θ2 = 90°: det D = 0 because det E = cos θ2 = 0; the manipulator itself is regular there.
TEST(Singularity, Theta2At90IsARepresentationSingularityOnly) {
  for (const char* name : {"xyz", "zyx"}) {
    const Parametrisation& c = *findParametrisation(name);
    const PoseAnalysis p = analysePose(paperManipulator(), c, Vec3(60, 90, 100));
    EXPECT_TRUE(p.representationSingular) << c.name;
    EXPECT_EQ(p.singularity, Singularity::None) << c.name;
    EXPECT_LT(std::abs(p.detD), 1e-12 * std::abs(p.detDOmega)) << c.name;
  }
}

// The analytic gradient of det D_ω against central differences of det D_ω itself (step 1e-5
// rad), for every parametrisation, random geometries and random poses; and its value is det D_ω.
TEST(Singularity, TheGradientOfDetDOmegaIsItsCentralDifference) {
  double worst = 0;
  for (const Parametrisation& c : parametrisations())
    for (int trial = 0; trial < 40; ++trial) {
      const Manipulator m = trial % 2 ? paperManipulator() : test::randomManipulator();
      Vec3 q = radians(test::randomAnglesDeg());
      if (c.ballRadiusDeg() > 0) q = (q.array() - std::numbers::pi).matrix() * 0.55;
      const DetDOmegaAndGradient d = detDOmegaAndGradient(m, orientation(c, q));
      const double scale = detDOmegaBound(m);
      EXPECT_NEAR(d.value, jacobianDOmega(m, orientation(c, q).rotation).determinant(),
                  1e-12 * scale);
      const double h = 1e-5;
      for (int j = 0; j < 3; ++j) {
        const Vec3 dq = Vec3::Unit(j) * h;
        const double difference =
            (jacobianDOmega(m, orientation(c, q + dq).rotation).determinant() -
             jacobianDOmega(m, orientation(c, q - dq).rotation).determinant()) /
            (2 * h);
        worst = std::max(worst, std::abs(d.gradient[j] - difference) / scale);
        EXPECT_NEAR(d.gradient[j], difference, 1e-7 * scale) << c.name << " q_" << j + 1;
      }
    }
  std::printf("worst |analytic − central difference| of ∇ det D_ω = %.3g of Hadamard's bound\n",
              worst);
}

/// exp([v]×), by Eigen's angle-axis rotation.
Mat3 turnBy(const Vec3& v) {
  return v.norm() > 0 ? Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix()
                      : Mat3::Identity();
}

/// The smallest |L(R) − target| that Levenberg–Marquardt on the inverse position reaches from
/// `start` without leaving the ball of 0.01 rad about `centre` (steps R ← exp([δ]×) R, with
/// L̇ = C⁻¹ D_ω ω: no parametrisation, so none of its singular spots).
double closestLengths(const Manipulator& m, const Vec3& target, Mat3 r, const Mat3& centre) {
  for (int k = 0; k < 200; ++k) {
    const Vec3 l = actuatorLengths(m, r);
    const Mat3 j = jacobianC(l).inverse() * jacobianDOmega(m, r);
    const Vec3 step =
        -(j.transpose() * j + 1e-10 * Mat3::Identity()).ldlt().solve(j.transpose() * (l - target));
    r = turnBy(step) * r;
    const Eigen::AngleAxisd away(r * centre.transpose());
    if (away.angle() > 0.01) r = turnBy(0.01 * away.axis()) * centre;
  }
  return (actuatorLengths(m, r) - target).norm();
}

// At singular orientations, lengths a little off the singular lengths along the normal are
// reached by orientations nearby (the two assembly modes that meet there), and a little off
// against it are not: checked by inverse position alone, a least-squares search about the pose.
// Among them poses at θ2 = 90°, where the XYZ angles are singular too.
TEST(Singularity, TheSingularLengthsNormalPointsToTheAssemblyModes) {
  const Manipulator m = paperManipulator();
  const Parametrisation& c = defaultParametrisation();
  int checked = 0, gimbalLocked = 0;
  for (const auto& [theta1, theta2] : {std::pair{60.0, 30.0},
                                       {60.0, 130.0},
                                       {200.0, 50.0},
                                       {10.0, 300.0},
                                       {60.0, 90.0},
                                       {250.0, 90.0}}) {
    for (double lo = 0; lo < 360; lo += 10) {
      const Vec3 a(theta1, theta2, lo), b(theta1, theta2, lo + 10);
      if (detDOmegaAt(m, a) * detDOmegaAt(m, b) >= 0) continue;
      const Mat3 pose =
          orientation(c, radians(typeIIPose(m, theta1, theta2, lo, lo + 10))).rotation;
      const Vec3 n = singularLengthsNormal(m, pose);
      ASSERT_NEAR(n.norm(), 1, 1e-12);
      const Vec3 l = actuatorLengths(m, pose);
      const Mat3 j = jacobianC(l).inverse() * jacobianDOmega(m, pose);
      EXPECT_LT((n.transpose() * j).norm(), 1e-6 * j.norm());  // normal to every direction of J
      const double epsilon = 1e-4;                             // mm
      // Started a little off the pose both ways about J's null direction, as the modes are.
      const Vec3 null = j.row(1).cross(j.row(2)).normalized();
      double reached = 1e9, unreached = 1e9;
      for (double side : {-1.0, 1.0}) {
        const Mat3 start = turnBy(side * 0.002 * null) * pose;
        reached = std::min(reached, closestLengths(m, l + epsilon * n, start, pose));
        unreached = std::min(unreached, closestLengths(m, l - epsilon * n, start, pose));
      }
      EXPECT_LT(reached, 1e-6 * epsilon) << "at θ = " << theta1 << ", " << theta2;
      EXPECT_GT(unreached, 0.5 * epsilon) << "at θ = " << theta1 << ", " << theta2;
      ++checked;
      gimbalLocked += theta2 == 90;
    }
  }
  EXPECT_GE(checked, 8);
  EXPECT_GE(gimbalLocked, 2);
}

}  // namespace
}  // namespace loci
