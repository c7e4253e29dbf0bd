/// @file test_dexterity.cpp
/// @brief The condition number of J = C⁻¹ D_ω against the eigenvalues of JᵀJ.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "kinematics/dexterity.hpp"
#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/parametrisation.hpp"
#include "test_support.hpp"

namespace loci {
namespace {

TEST(ConditionNumber, IsTheSquareRootOfTheEigenvalueRatioOfJTJ) {
  for (int n = 0; n < 300; ++n) {
    const Manipulator m = n < 100 ? paperManipulator() : test::randomManipulator();
    const Mat3 r = orientation(defaultParametrisation(), radians(test::randomAnglesDeg())).rotation;
    const Vec3 lengths = actuatorLengths(m, r);
    const Mat3 dOmega = jacobianDOmega(m, r);
    Mat3 j = dOmega;
    for (int i = 0; i < 3; ++i) j.row(i) /= 2 * lengths[i];
    const Vec3 lambda = Eigen::SelfAdjointEigenSolver<Mat3>(j.transpose() * j).eigenvalues();
    if (lambda[0] < 1e-12 * lambda[2]) continue;  // too close to singular for this reference
    const double expected = std::sqrt(lambda[2] / lambda[0]);
    const double kappa = conditionNumber(lengths, dOmega);
    EXPECT_GE(kappa, 1.0);
    // Squaring J costs the reference a relative error of about ε κ² in λ_min.
    EXPECT_NEAR(kappa, expected, std::max(1e-12, 4e-16 * expected * expected) * expected);
  }
}

TEST(ConditionNumber, IsOneForAnIsotropicJacobian) {
  // J = C⁻¹ D_ω = I when D_ω = diag(2 L_i).
  const Vec3 lengths(100, 200, 300);
  EXPECT_NEAR(conditionNumber(lengths, jacobianC(lengths)), 1.0, 1e-14);
}

TEST(ConditionNumber, IsInfiniteWhenSingular) {
  Mat3 rankTwo;
  rankTwo << 1, 2, 3, 2, 4, 6, 0, 1, 1;
  // σ_min is zero up to rounding: κ is at least 1/ε.
  EXPECT_GT(conditionNumber(Vec3(100, 100, 100), rankTwo), 1e15);
  EXPECT_TRUE(std::isinf(conditionNumber(Vec3(100, 0, 100), Mat3::Identity())));
}

// κ is infinite once σ_min ≤ 2⁻⁵² σ_max (J = diag(1, 1, s) has σ_min / σ_max = s), finite above.
TEST(ConditionNumber, IsInfiniteAtTheRoundingOfTheSvd) {
  const Vec3 lengths(0.5, 0.5, 0.5);  // C⁻¹ = I
  const auto kappa = [&](double s) { return conditionNumber(lengths, Vec3(1, 1, s).asDiagonal()); };
  EXPECT_TRUE(std::isinf(kappa(std::ldexp(1.0, -52))));
  EXPECT_TRUE(std::isinf(kappa(std::ldexp(1.0, -60))));
  EXPECT_TRUE(std::isinf(kappa(0)));
  EXPECT_EQ(kappa(std::ldexp(1.0, -51)), std::ldexp(1.0, 51));
  EXPECT_EQ(kappa(1e-10), 1e10);
}

}  // namespace
}  // namespace loci
