/// @file test_rotation.cpp
/// @brief R is a rotation; ∂R/∂θ_j and E agree with finite differences; the conventions are
/// the products the paper prints (eq. 4 and section 5).
#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/convention.hpp"
#include "kinematics/rotation.hpp"
#include "test_support.hpp"

namespace loci {
namespace {

using test::randomAnglesDeg;

TEST(Convention, KnownNamesAreFoundAndOthersAreNot) {
  ASSERT_NE(findConvention("xyz"), nullptr);
  ASSERT_NE(findConvention("zyx"), nullptr);
  EXPECT_EQ(findConvention("xyz")->name, "xyz");
  EXPECT_EQ(findConvention("XYZ"), nullptr);
  EXPECT_EQ(findConvention(""), nullptr);
  EXPECT_EQ(&defaultConvention(), findConvention("xyz"));
}

TEST(Convention, EveryAngleDrivesExactlyOneFactor) {
  for (const Convention& c : conventions())
    for (int j = 0; j < 3; ++j) {
      int used = 0;
      for (const RotationFactor& f : c.factors) used += f.weights[j] != 0;
      EXPECT_EQ(used, 1) << c.name << " θ" << j + 1;
    }
}

// The paper's printed matrix (eq. 4), entry by entry.
TEST(Convention, XyzIsThePapersEquation4) {
  for (int n = 0; n < 50; ++n) {
    const Vec3 t = radians(randomAnglesDeg());
    const double c1 = std::cos(t[0]), s1 = std::sin(t[0]), c2 = std::cos(t[1]), s2 = std::sin(t[1]),
                 c3 = std::cos(t[2]), s3 = std::sin(t[2]);
    Mat3 paper;
    paper << c2 * c3, -c2 * s3, s2,                                 //
        s1 * s2 * c3 + c1 * s3, -s1 * s2 * s3 + c1 * c3, -s1 * c2,  //
        -c1 * s2 * c3 + s1 * s3, c1 * s2 * s3 + s1 * c3, c1 * c2;
    EXPECT_MATRIX_NEAR(orientation(*findConvention("xyz"), t).rotation, paper, 1e-15);
  }
}

// The paper's printed roll-pitch-yaw matrix (section 5), entry by entry.
TEST(Convention, ZyxIsThePapersRollPitchYaw) {
  for (int n = 0; n < 50; ++n) {
    const Vec3 t = radians(randomAnglesDeg());
    const double c1 = std::cos(t[0]), s1 = std::sin(t[0]), c2 = std::cos(t[1]), s2 = std::sin(t[1]),
                 c3 = std::cos(t[2]), s3 = std::sin(t[2]);
    Mat3 paper;
    paper << c2 * c3, s1 * s2 * c3 - c1 * s3, c1 * s2 * c3 + s1 * s3,  //
        c2 * s3, s1 * s2 * s3 + c1 * c3, c1 * s2 * s3 - s1 * c3,       //
        -s2, s1 * c2, c1 * c2;
    EXPECT_MATRIX_NEAR(orientation(*findConvention("zyx"), t).rotation, paper, 1e-15);
  }
}

TEST(Rotation, IsOrthonormalWithDeterminantOne) {
  for (const Convention& c : conventions())
    for (int n = 0; n < 200; ++n) {
      const Mat3 r = orientation(c, radians(randomAnglesDeg())).rotation;
      EXPECT_MATRIX_NEAR(r.transpose() * r, Mat3::Identity(), 1e-14) << c.name;
      EXPECT_NEAR(r.determinant(), 1.0, 1e-14) << c.name;
    }
}

TEST(Rotation, BasicDerivativesMatchCentralDifferences) {
  const double h = 1e-6;
  for (Axis axis : {Axis::X, Axis::Y, Axis::Z})
    for (double a : {0.0, 0.3, 1.7, -2.9}) {
      const Mat3 fd = (basicRotation(axis, std::cos(a + h), std::sin(a + h)) -
                       basicRotation(axis, std::cos(a - h), std::sin(a - h))) /
                      (2 * h);
      // Central difference: error h²/6 · |R'''| ≤ h²/6, plus rounding ~ 1e-16 / h.
      EXPECT_MATRIX_NEAR(basicRotationDerivative(axis, std::cos(a), std::sin(a)), fd, 1e-9);
    }
}

TEST(Rotation, PartialDerivativesMatchCentralDifferences) {
  const double h = 1e-6;
  double worst = 0;
  for (const Convention& c : conventions())
    for (int n = 0; n < 200; ++n) {
      const Vec3 t = radians(randomAnglesDeg());
      const Orientation o = orientation(c, t);
      for (int j = 0; j < 3; ++j) {
        const Vec3 step = h * Vec3::Unit(j);
        const Mat3 fd =
            (orientation(c, t + step).rotation - orientation(c, t - step).rotation) / (2 * h);
        worst = std::max(worst, (o.derivative[j] - fd).cwiseAbs().maxCoeff());
        EXPECT_MATRIX_NEAR(o.derivative[j], fd, 1e-9) << c.name << " ∂R/∂θ" << j + 1;
      }
    }
  RecordProperty("worst_fd_error", std::to_string(worst));
  std::printf("worst |∂R/∂θ − central difference| = %.3e\n", worst);
}

// ω = E θ̇ against the angular velocity of a finite-difference Ṙ: [ω]× = Ṙ Rᵀ.
TEST(AngularVelocityMap, MatchesFiniteDifferenceOfTheRotation) {
  const double h = 1e-6;
  for (const Convention& c : conventions())
    for (int n = 0; n < 100; ++n) {
      const Vec3 t = radians(randomAnglesDeg());
      const Vec3 rate = Vec3::Random();
      const Mat3 rDot =
          (orientation(c, t + h * rate).rotation - orientation(c, t - h * rate).rotation) / (2 * h);
      const Mat3 skew = rDot * orientation(c, t).rotation.transpose();
      EXPECT_MATRIX_NEAR(skew, -skew.transpose(), 1e-8) << c.name;
      EXPECT_MATRIX_NEAR(angularVelocityMap(orientation(c, t)) * rate, vee(skew), 1e-8) << c.name;
    }
}

TEST(AngularVelocityMap, DeterminantIsCosTheta2) {
  for (const Convention& c : conventions())
    for (int n = 0; n < 200; ++n) {
      const Vec3 t = radians(randomAnglesDeg());
      EXPECT_NEAR(angularVelocityMap(orientation(c, t)).determinant(), std::cos(t[1]), 1e-14)
          << c.name;
    }
}

}  // namespace
}  // namespace loci
