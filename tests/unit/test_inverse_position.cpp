/// @file test_inverse_position.cpp
/// @brief The actuator lengths (eq. 1–5) against the paper's printed values and eq. (5).
#include <gtest/gtest.h>

#include "kinematics/inverse_position.hpp"
#include "kinematics/parametrisation.hpp"
#include "test_support.hpp"

namespace loci {
namespace {

// Section 5: the lengths at (30°, 130°, 230°), xyz, printed to 4 decimals (the paper misprints
// L3 once as 677.0713; 667.0713 is the value it uses).
TEST(InversePosition, PapersLengthsAt30_130_230) {
  const Orientation o = orientation(*findParametrisation("xyz"), radians(Vec3(30, 130, 230)));
  const Vec3 lengths = actuatorLengths(paperManipulator(), o.rotation);
  EXPECT_NEAR(lengths[0], 400.1622, 5e-5);
  EXPECT_NEAR(lengths[1], 233.9549, 5e-5);
  EXPECT_NEAR(lengths[2], 667.0713, 5e-5);
}

// Eq. (5): L_i² = A_i² + B_i² − 2 Σ_r A_ir (R B_i)_r, written out with the entries r_kl.
TEST(InversePosition, AgreesWithEquation5) {
  for (int n = 0; n < 200; ++n) {
    const Manipulator m = n == 0 ? paperManipulator() : test::randomManipulator();
    for (const Parametrisation& c : parametrisations()) {
      const Mat3 r = orientation(c, radians(test::randomAnglesDeg())).rotation;
      const Vec3 lengths = actuatorLengths(m, r);
      for (int i = 0; i < 3; ++i) {
        const Vec3& a = m.base[i];
        const Vec3& b = m.platform[i];
        const double squared = a.squaredNorm() + b.squaredNorm() -
                               2 * (a.x() * (r(0, 0) * b.x() + r(0, 1) * b.y() + r(0, 2) * b.z()) +
                                    a.y() * (r(1, 0) * b.x() + r(1, 1) * b.y() + r(1, 2) * b.z()) +
                                    a.z() * (r(2, 0) * b.x() + r(2, 1) * b.y() + r(2, 2) * b.z()));
        EXPECT_NEAR(lengths[i] * lengths[i], squared, 1e-9 * (a.squaredNorm() + b.squaredNorm()));
      }
    }
  }
}

TEST(InversePosition, LengthIsZeroWhereThePlatformPointMeetsTheBasePoint) {
  Manipulator m = paperManipulator();
  const Mat3 r = orientation(defaultParametrisation(), radians(Vec3(10, 20, 30))).rotation;
  m.platform[1] = r.transpose() * m.base[1];
  EXPECT_NEAR(actuatorLengths(m, r)[1], 0.0, 1e-12);
}

}  // namespace
}  // namespace loci
