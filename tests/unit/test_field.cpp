/// @file test_field.cpp
/// @brief Every field's analytic gradient (fieldValueAndGradient) against central differences
/// of its per-pose value, in every parametrisation.
#include <gtest/gtest.h>

#include <cmath>

#include "fields/field.hpp"
#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/singularity.hpp"
#include "test_support.hpp"

namespace loci {
namespace {

TEST(FieldGradient, MatchesCentralDifferencesOfEveryFieldInEveryParametrisation) {
  for (const Parametrisation& c : parametrisations())
    for (int n = 0; n < 40; ++n) {
      const Manipulator m = n < 10 ? paperManipulator() : test::randomManipulator();
      const Vec3 q = test::randomAnglesDeg();
      for (Field f : kAllFields) {
        if (describe(f).leg > 3) continue;  // the paper's family has three legs
        const FieldValueAndGradient d = fieldValueAndGradient(f, m, c, q);
        // The scale of the field's rounding: Hadamard's bound for the determinants (det E is a
        // number of order 1), the longest length for the lengths, and 8 times its cube for det C.
        const double scale = f == Field::DetC                  ? 8e9
                             : describe(f).usesLengths         ? 1000.0
                             : f == Field::DetE                ? 1.0
                             : f == Field::DetDOmegaNormalised ? 1.0
                                                               : detDOmegaBound(m);
        EXPECT_NEAR(d.value, evaluateField(f, m, c, q), 1e-13 * scale) << fieldName(f);
        const double h = 1e-4;  // degrees
        for (int j = 0; j < 3; ++j) {
          const Vec3 step = h * Vec3::Unit(j);
          const double difference =
              (evaluateField(f, m, c, q + step) - evaluateField(f, m, c, q - step)) / (2 * h);
          EXPECT_NEAR(d.gradient[j], difference, 1e-9 * scale)
              << c.name << ", " << fieldName(f) << ", ∂/∂q" << j + 1 << " at " << q.transpose();
        }
      }
    }
}

// ∂L_i/∂q is row i of C⁻¹ D (eq. 8–9, L̇ = C⁻¹ D θ̇ with the paper's sign of D): jacobianC and
// jacobianD, themselves tested against the paper's Q1…Q21 and finite differences.
TEST(FieldGradient, LengthsAreRowsOfCInverseD) {
  const Manipulator m = paperManipulator();
  const Parametrisation& c = defaultParametrisation();
  for (const Vec3& q : {Vec3(30, 130, 230), Vec3(60, 10, 300), Vec3(200, 250, 45)}) {
    const Orientation o = orientation(c, radians(q));
    const Mat3 lengthRates = jacobianC(actuatorLengths(m, o.rotation)).inverse() * jacobianD(m, o);
    for (int i = 0; i < 3; ++i) {
      const FieldValueAndGradient d = fieldValueAndGradient(kAllFields[3 + i], m, c, q);
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(d.gradient[j], radians(lengthRates(i, j)), 1e-12);
    }
  }
}

}  // namespace
}  // namespace loci
