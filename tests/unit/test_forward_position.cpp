/// @file test_forward_position.cpp
/// @brief Forward position against independent computations: the inverse position of random
/// rotations given back among the modes, every mode reproducing its lengths, an even count, and
/// no mode missed by a dense search of Levenberg–Marquardt from many seeds; and the inverse of
/// every parametrisation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "kinematics/forward_position.hpp"
#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/parametrisation.hpp"
#include "kinematics/rotation_equations.hpp"
#include "kinematics/singularity.hpp"
#include "test_support.hpp"

namespace loci {
namespace {

double residualOf(const Manipulator& m, const Mat3& r, const Vec3& lengths) {
  return (actuatorLengths(m, r) - lengths).cwiseAbs().maxCoeff();
}

/// The distinct solutions that Levenberg–Marquardt on the inverse position reaches from `seeds`
/// random rotations (a lower bound on the modes, independent of the eigenvalue method).
std::vector<Mat3> denseSearch(const Manipulator& m, const Vec3& lengths, int seeds) {
  std::vector<Mat3> found;
  for (int s = 0; s < seeds; ++s) {
    Mat3 r = test::randomRotation();
    for (int k = 0; k < 100; ++k) {
      const Vec3 l = actuatorLengths(m, r);
      const Mat3 j = jacobianC(l).inverse() * jacobianDOmega(m, r);
      const double mu = 1e-3 * j.squaredNorm();
      const Vec3 step =
          -(j.transpose() * j + mu * Mat3::Identity()).ldlt().solve(j.transpose() * (l - lengths));
      if (step.norm() > 0) r = Eigen::AngleAxisd(step.norm(), step.normalized()) * r;
    }
    if (residualOf(m, r, lengths) > 1e-7) continue;
    if (std::none_of(found.begin(), found.end(),
                     [&](const Mat3& f) { return test::angleBetween(f, r) < 1e-5; }))
      found.push_back(r);
  }
  return found;
}

// Random rotations and random designs: the lengths of R* give back R* among the modes, every mode
// reproduces the lengths to 1e-9 mm, and the modes come in an even number (complex solutions in
// conjugate pairs) away from singularities.
TEST(ForwardPosition, GivesBackTheRotationAmongEvenlyManyModes) {
  int trials = 0, total = 0;
  std::array<int, 9> counts{};
  for (int k = 0; k < 300; ++k) {
    const Manipulator m = k % 3 ? test::randomManipulator() : paperManipulator();
    const Mat3 truth = test::randomRotation();
    const Vec3 lengths = actuatorLengths(m, truth);
    if (lengths.minCoeff() < 1) continue;  // an actuator at zero length: type I
    const std::vector<AssemblyMode> modes = forwardPosition(m, lengths);
    double nearest = 1e9;
    for (const AssemblyMode& mode : modes) {
      EXPECT_LE(residualOf(m, mode.rotation, lengths), 1e-9);
      EXPECT_LE(mode.residual, 1e-9);
      EXPECT_NEAR((mode.rotation.transpose() * mode.rotation - Mat3::Identity()).norm(), 0, 1e-12);
      nearest = std::min(nearest, test::angleBetween(mode.rotation, truth));
    }
    EXPECT_LT(nearest, 1e-9) << "trial " << k;
    const bool singular =
        std::abs(normalizedDetDOmega(m, jacobianDOmega(m, truth).determinant())) < 1e-6;
    if (!singular) {
      EXPECT_EQ(modes.size() % 2, 0u) << "trial " << k;
      ++counts[std::min<std::size_t>(modes.size(), 8)];
    }
    EXPECT_LE(modes.size(), 8u);
    ++trials;
    total += static_cast<int>(modes.size());
  }
  EXPECT_GT(trials, 250);
  std::printf("%d trials, %d modes; trials by number of modes (0 to 8):", trials, total);
  for (int c : counts) std::printf(" %d", c);
  std::printf("\n");
}

// No mode missed: every solution a dense search of Levenberg–Marquardt finds from 3000 seeds is
// among the modes, for the paper's check pose and for random designs.
TEST(ForwardPosition, MissesNoSolutionADenseSearchFinds) {
  const Manipulator paper = paperManipulator();
  const Vec3 check(400.1622, 233.9549, 667.0713);  // the paper's lengths at (30°, 130°, 230°)
  std::vector<std::pair<Manipulator, Vec3>> cases{
      {paper,
       actuatorLengths(
           paper, orientation(defaultParametrisation(), radians(Vec3(30, 130, 230))).rotation)}};
  for (int k = 0; k < 4; ++k) {
    const Manipulator m = test::randomManipulator();
    cases.emplace_back(m, actuatorLengths(m, test::randomRotation()));
  }
  for (const auto& [m, lengths] : cases) {
    const std::vector<AssemblyMode> modes = forwardPosition(m, lengths);
    const std::vector<Mat3> found = denseSearch(m, lengths, 3000);
    EXPECT_GE(modes.size(), found.size());
    for (const Mat3& f : found) {
      double nearest = 1e9;
      for (const AssemblyMode& mode : modes)
        nearest = std::min(nearest, test::angleBetween(mode.rotation, f));
      EXPECT_LT(nearest, 1e-6);
    }
    std::printf("%zu modes; the dense search found %zu\n", modes.size(), found.size());
  }
  // The check pose's lengths as the paper prints them (4 decimals): its pose among the modes.
  const std::vector<AssemblyMode> modes = forwardPosition(paper, check);
  const Mat3 pose = orientation(defaultParametrisation(), radians(Vec3(30, 130, 230))).rotation;
  double nearest = 1e9;
  for (const AssemblyMode& mode : modes)
    nearest = std::min(nearest, test::angleBetween(mode.rotation, pose));
  EXPECT_LT(nearest, 1e-5);  // the printed lengths are rounded to 5e-5 mm
}

// Lengths no orientation has: no mode, and no failure.
TEST(ForwardPosition, UnreachableLengthsHaveNoMode) {
  const Manipulator m = paperManipulator();
  EXPECT_TRUE(forwardPosition(m, Vec3(10, 10, 10)).empty());
  EXPECT_TRUE(forwardPosition(m, Vec3(2000, 2000, 2000)).empty());
}

// At a singular orientation two modes meet: given once, and flagged.
TEST(ForwardPosition, ModesThatMeetAreGivenOnceAndFlagged) {
  const Manipulator m = paperManipulator();
  const Parametrisation& xyz = defaultParametrisation();
  // A zero of det D_ω along θ3 at θ1 = 60°, θ2 = 30°, by bisection.
  const auto det = [&](double t3) {
    return jacobianDOmega(m, orientation(xyz, radians(Vec3(60, 30, t3))).rotation).determinant();
  };
  double lo = 0, hi = 10;
  while (det(lo) * det(hi) > 0) lo += 10, hi += 10;
  for (int k = 0; k < 200 && hi - lo > 1e-14; ++k)
    ((det(lo) < 0) == (det(0.5 * (lo + hi)) < 0) ? lo : hi) = 0.5 * (lo + hi);
  const Mat3 singular = orientation(xyz, radians(Vec3(60, 30, 0.5 * (lo + hi)))).rotation;
  const std::vector<AssemblyMode> modes = forwardPosition(m, actuatorLengths(m, singular));
  int near = 0;
  for (const AssemblyMode& mode : modes)
    if (test::angleBetween(mode.rotation, singular) < 1e-4) {
      ++near;
      EXPECT_TRUE(mode.merged);
    }
  EXPECT_EQ(near, 1);
}

// The inverse of every parametrisation at random rotations and at the awkward ones — the
// identity, half-turns about each axis, the XYZ angles' gimbal lock — and, for angle triples,
// every coordinate in [0, 2π) (no −0, no 2π).
TEST(Parametrisations, CoordinatesOfAwkwardRotationsGiveThemBack) {
  std::vector<Mat3> awkward{Mat3::Identity()};
  for (int a = 0; a < 3; ++a)
    awkward.push_back(Eigen::AngleAxisd(std::numbers::pi, Vec3::Unit(a)).toRotationMatrix());
  awkward.push_back(orientation(defaultParametrisation(), radians(Vec3(20, 90, 40))).rotation);
  awkward.push_back(orientation(defaultParametrisation(), radians(Vec3(20, -90, 40))).rotation);
  for (const Parametrisation& c : parametrisations())
    for (const Mat3& r : awkward) {
      const Vec3 q = c.coordinatesOf(r);
      EXPECT_LT((orientation(c, q).rotation - r).norm(), 1e-12) << c.name;
      if (c.ballRadiusDeg() == 0)
        for (int j = 0; j < 3; ++j) {
          EXPECT_FALSE(std::signbit(q[j])) << c.name;
          EXPECT_LT(q[j], 2 * std::numbers::pi) << c.name;
        }
    }
}

// Every parametrisation's documented range (docs/MATHEMATICS.md, "Coordinates' ranges"): the
// same rotation, within the range, never −0, at random coordinates of ten turns and more.
TEST(Parametrisations, CoordinatesInRangeAreTheSameRotationWithinTheRange) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> wide(-3600, 3600);
  for (const Parametrisation& c : parametrisations())
    for (int k = 0; k < 300; ++k) {
      Vec3 q(wide(random), wide(random), wide(random));
      if (k < 8) q = Vec3(k & 1 ? -0.0 : 360, k & 2 ? -180 : 180, k & 4 ? -540 : 720);
      const Vec3 p = c.inRangeDeg(q);
      EXPECT_LT((orientation(c, radians(p)).rotation - orientation(c, radians(q)).rotation).norm(),
                1e-12)
          << c.name << " " << q.transpose();
      for (int j = 0; j < 3; ++j) EXPECT_FALSE(p[j] == 0 && std::signbit(p[j])) << c.name;  // no −0
      if (c.name == "rotvec") {
        EXPECT_LE(p.norm(), 180 * (1 + 1e-15)) << q.transpose();
      } else if (c.name == "tilt-torsion") {
        EXPECT_GT(p[0], -180);
        EXPECT_LE(p[0], 180);
        EXPECT_GE(p[1], 0);
        EXPECT_LE(p[1], 180);
        EXPECT_GT(p[2], -180);
        EXPECT_LE(p[2], 180);
      } else {
        for (int j = 0; j < 3; ++j) {
          EXPECT_GE(p[j], 0);
          EXPECT_LT(p[j], 360);
        }
      }
      EXPECT_LT(
          (orientation(c, radians(c.coordinatesInRangeDeg(orientation(c, radians(q)).rotation)))
               .rotation -
           orientation(c, radians(q)).rotation)
              .norm(),
          1e-12)
          << c.name;
    }
}

// At the ends of the ranges, as printed: a value that would print as an open end prints as the
// closed end; nothing else moves.
TEST(Parametrisations, AValuePrintedAsAnOpenEndIsItsClosedEnd) {
  const Parametrisation& xyz = *findParametrisation("xyz");
  EXPECT_EQ(xyz.inRangeDeg(Vec3(359.9999996, -1e-12, 360), 6), Vec3(0, 0, 0));
  EXPECT_EQ(xyz.inRangeDeg(Vec3(359.9999996, -1e-17, 720)), Vec3(359.9999996, 0, 0));
  EXPECT_EQ(xyz.inRangeDeg(Vec3(359.9999994, -0.0, 365), 6), Vec3(359.9999994, 0, 5));
  EXPECT_EQ(xyz.inRangeDeg(Vec3(-1e-3, 1e-3, 0), 2), Vec3(0, 1e-3, 0));  // "360.00"
  const Parametrisation& tt = *findParametrisation("tilt-torsion");
  EXPECT_EQ(tt.inRangeDeg(Vec3(-179.9999997, 30, 180.0000004), 6), Vec3(180, 30, 180));
  EXPECT_EQ(tt.inRangeDeg(Vec3(-180, 180, -180)), Vec3(180, 180, 180));
  EXPECT_EQ(tt.inRangeDeg(Vec3(10, 245.7, 20)), Vec3(-170, 360 - 245.7, 20));  // tilt −114.3°
  EXPECT_EQ(tt.inRangeDeg(Vec3(10, -30, 20)), Vec3(-170, 30, 20));
  EXPECT_EQ(tt.inRangeDeg(Vec3(190, 30, 540)), Vec3(-170, 30, 180));
  const Parametrisation& rotvec = *findParametrisation("rotvec");
  EXPECT_EQ(rotvec.inRangeDeg(Vec3(0, 180, 0)), Vec3(0, 180, 0));  // the closed ball
  EXPECT_LT((rotvec.inRangeDeg(Vec3(0, 0, 200)) - Vec3(0, 0, -160)).norm(), 1e-13);
  EXPECT_LT((rotvec.inRangeDeg(Vec3(0, -400, 0)) - Vec3(0, -40, 0)).norm(), 1e-13);
  EXPECT_EQ(rotvec.inRangeDeg(Vec3(-0.0, 0, -0.0)), Vec3(0, 0, 0));
  EXPECT_FALSE(std::signbit(rotvec.inRangeDeg(Vec3(-0.0, 0, -0.0))[0]));
}

// The inverse of every parametrisation: R(coordinatesOf(R)) = R for random rotations.
TEST(Parametrisations, CoordinatesOfARotationGiveItBack) {
  for (const Parametrisation& c : parametrisations())
    for (int k = 0; k < 200; ++k) {
      const Mat3 r = test::randomRotation();
      const Vec3 q = c.coordinatesOf(r);
      EXPECT_LT((orientation(c, q).rotation - r).norm(), 1e-12) << c.name;
      if (c.ballRadiusDeg() > 0) {
        EXPECT_LE(q.norm(), std::numbers::pi + 1e-12);
      }
    }
}

// The equations of revolute legs, unit a_i and b_i (a spherical 3-RRR's w_i and v0_i, c_i its
// cos α2 for the pose R*), not the lengths': R* is among rotationsSolving's candidates before any
// polishing, for random designs and poses, and the candidate nearest it solves the equations.
TEST(RotationEquations, UnitAxesOfRevoluteLegsGiveThePoseBack) {
  const auto unit = [] {
    std::normal_distribution<double> gauss;
    return Vec3(gauss(test::rng()), gauss(test::rng()), gauss(test::rng())).normalized();
  };
  double worst = 0, worstResidual = 0;
  for (int n = 0; n < 300; ++n) {
    const Mat3 pose = test::randomRotation();
    std::array<RotationEquation, 3> equations;
    for (RotationEquation& e : equations) {
      e.a = unit();
      e.b = unit();
      e.c = e.a.dot(pose * e.b);
    }
    const auto candidates = rotationsSolving(equations);
    ASSERT_TRUE(candidates.has_value() && !candidates->empty()) << n;
    double nearest = 1e9;
    for (const Mat3& r : *candidates) nearest = std::min(nearest, test::angleBetween(r, pose));
    worst = std::max(worst, nearest);
    const Mat3& found = *std::min_element(
        candidates->begin(), candidates->end(), [&](const Mat3& x, const Mat3& y) {
          return test::angleBetween(x, pose) < test::angleBetween(y, pose);
        });
    for (const RotationEquation& e : equations)
      worstResidual = std::max(worstResidual, std::abs(e.a.dot(found * e.b) - e.c));
  }
  EXPECT_LE(worst, 1e-8);  // 2.7e-11 measured
  EXPECT_LE(worstResidual, 1e-8);
  std::printf("rotationsSolving, unit axes: worst angle to the pose %.3g rad, residual %.3g\n",
              worst, worstResidual);
}

}  // namespace
}  // namespace loci
