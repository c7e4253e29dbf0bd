/// @file test_support.hpp
/// @brief Shared helpers for the kinematics tests: random poses and geometries, and a matrix
/// comparison that prints both values and the norm of their difference.
#pragma once

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "kinematics/manipulator.hpp"
#include "kinematics/types.hpp"

namespace loci::test {

/// A fixed-seed generator, so that a failure can be reproduced.
inline std::mt19937_64& rng() {
  static std::mt19937_64 generator(20041977);
  return generator;
}

/// Angles uniformly in [0°, 360°)³.
inline Vec3 randomAnglesDeg() {
  std::uniform_real_distribution<double> u(0.0, 360.0);
  return Vec3(u(rng()), u(rng()), u(rng()));
}

/// A random geometry: every coordinate uniform in [−400, 400] mm.
inline Manipulator randomManipulator() {
  std::uniform_real_distribution<double> u(-400.0, 400.0);
  Manipulator m;
  for (int i = 0; i < 3; ++i) {
    m.base[i] = Vec3(u(rng()), u(rng()), u(rng()));
    m.platform[i] = Vec3(u(rng()), u(rng()), u(rng()));
  }
  return m;
}

/// A rotation from a random quaternion (not uniform on SO(3), which no test needs).
inline Mat3 randomRotation() {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Quaterniond q(u(rng()), u(rng()), u(rng()), u(rng()));
  return q.normalized().toRotationMatrix();
}

/// The geodesic angle between two rotations (radians).
inline double angleBetween(const Mat3& a, const Mat3& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

/// Passes when ‖a − b‖_max ≤ tolerance; prints both matrices and the difference otherwise.
template <typename A, typename B>
::testing::AssertionResult matricesNear(const char* aExpr, const char* bExpr, const char*,
                                        const A& a, const B& b, double tolerance) {
  const double error = (a - b).cwiseAbs().maxCoeff();
  if (error <= tolerance) return ::testing::AssertionSuccess();
  std::ostringstream s;
  s << aExpr << " and " << bExpr << " differ by " << error << " (max |a − b|) > " << tolerance
    << "\n"
    << aExpr << " =\n"
    << a << "\n"
    << bExpr << " =\n"
    << b;
  return ::testing::AssertionFailure() << s.str();
}

}  // namespace loci::test

#define EXPECT_MATRIX_NEAR(a, b, tolerance) \
  EXPECT_PRED_FORMAT3(::loci::test::matricesNear, a, b, tolerance)
