/// @file test_jacobians.cpp
/// @brief C, D and D_ω against independent computations: the paper's printed Q1…Q21 (section
/// 4), central finite differences of the lengths, and det D = cos θ2 · det D_ω.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "kinematics/inverse_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/parametrisation.hpp"
#include "test_support.hpp"

namespace loci {
namespace {

using test::randomAnglesDeg;
using test::randomManipulator;

// D for xyz, written out as the paper prints it (section 4, eq. 9 with Q1…Q21).
Mat3 papersD(const Manipulator& m, const Vec3& t) {
  const double c1 = std::cos(t[0]), s1 = std::sin(t[0]), c2 = std::cos(t[1]), s2 = std::sin(t[1]),
               c3 = std::cos(t[2]), s3 = std::sin(t[2]);
  const double q1 = c1 * s2 * c3 - s1 * s3, q2 = -c1 * s2 * s3 - s1 * c3, q3 = -c1 * c2,
               q4 = s1 * s2 * c3 + c1 * s3, q5 = -s1 * s2 * s3 + c1 * c3, q6 = -s1 * c2,
               q7 = -s2 * c3, q8 = s2 * s3, q9 = c2, q10 = s1 * c2 * c3, q11 = -s1 * c2 * s3,
               q12 = s1 * s2, q13 = -c1 * c2 * c3, q14 = c1 * c2 * s3, q15 = -c1 * s2,
               q16 = -c2 * s3, q17 = -c2 * c3, q18 = -s1 * s2 * s3 + c1 * c3,
               q19 = -s1 * s2 * c3 - c1 * s3, q20 = c1 * s2 * s3 + s1 * c3,
               q21 = c1 * s2 * c3 - s1 * s3;
  Mat3 d;
  for (int i = 0; i < 3; ++i) {
    const double ax = m.base[i].x(), ay = m.base[i].y(), az = m.base[i].z();
    const double bx = m.platform[i].x(), by = m.platform[i].y(), bz = m.platform[i].z();
    d(i, 0) = -2 * ay * bx * q1 - 2 * ay * by * q2 - 2 * ay * bz * q3 - 2 * az * bx * q4 -
              2 * az * by * q5 - 2 * az * bz * q6;
    d(i, 1) = -2 * ax * bx * q7 - 2 * ax * by * q8 - 2 * ax * bz * q9 - 2 * ay * bx * q10 -
              2 * ay * by * q11 - 2 * ay * bz * q12 - 2 * az * bx * q13 - 2 * az * by * q14 -
              2 * az * bz * q15;
    d(i, 2) = -2 * ax * bx * q16 - 2 * ax * by * q17 - 2 * ay * bx * q18 - 2 * ay * by * q19 -
              2 * az * bx * q20 - 2 * az * by * q21;
  }
  return d;
}

TEST(JacobianD, XyzMatchesThePapersQ1ToQ21) {
  for (int n = 0; n < 500; ++n) {
    const Manipulator m = n < 250 ? paperManipulator() : randomManipulator();
    const Vec3 t = radians(randomAnglesDeg());
    const Mat3 d = jacobianD(m, orientation(*findParametrisation("xyz"), t));
    EXPECT_MATRIX_NEAR(d, papersD(m, t), 1e-9 * papersD(m, t).cwiseAbs().maxCoeff());
  }
}

TEST(JacobianC, IsTwiceTheLengthsOnTheDiagonal) {
  const Vec3 lengths(400.25, 233.5, 667.125);
  Mat3 expected = Mat3::Zero();
  expected.diagonal() << 800.5, 467.0, 1334.25;
  EXPECT_MATRIX_NEAR(jacobianC(lengths), expected, 0.0);
  EXPECT_DOUBLE_EQ(determinantC(lengths), 800.5 * 467.0 * 1334.25);
}

// L̇ = C⁻¹ D θ̇ (the velocity relation with the paper's D and the corrected sign): column j of
// C⁻¹ D is ∂L/∂θ_j, compared with central differences of the lengths.
TEST(JacobianD, MatchesCentralDifferencesOfTheLengths) {
  const double h = 1e-5;  // rad; truncation h²/6·|L'''| ~ 1e-8 mm, rounding ~ 1e-16·L/h ~ 1e-8
  double worstRelative = 0;
  int checked = 0;
  for (const Parametrisation& c : parametrisations())
    for (int n = 0; n < 400; ++n) {
      const Manipulator m = n < 200 ? paperManipulator() : randomManipulator();
      const Vec3 t = radians(randomAnglesDeg());
      const Orientation o = orientation(c, t);
      const Vec3 lengths = actuatorLengths(m, o.rotation);
      if (lengths.minCoeff() < 1.0) continue;  // |·| is not smooth at L = 0
      const Mat3 analytic = jacobianC(lengths).inverse() * jacobianD(m, o);
      Mat3 fd;
      for (int j = 0; j < 3; ++j) {
        const Vec3 step = h * Vec3::Unit(j);
        fd.col(j) = (actuatorLengths(m, orientation(c, t + step).rotation) -
                     actuatorLengths(m, orientation(c, t - step).rotation)) /
                    (2 * h);
      }
      const double scale = std::max(1.0, analytic.cwiseAbs().maxCoeff());
      const double relative = (analytic - fd).cwiseAbs().maxCoeff() / scale;
      worstRelative = std::max(worstRelative, relative);
      EXPECT_LE(relative, 1e-7) << c.name << " at " << t.transpose() << "\nC⁻¹D =\n"
                                << analytic << "\nfinite differences =\n"
                                << fd;
      ++checked;
    }
  EXPECT_GT(checked, 700);
  std::printf("worst relative |C⁻¹D − ∂L/∂θ (central difference)| = %.3e over %d poses\n",
              worstRelative, checked);
  RecordProperty("worst_fd_relative_error", std::to_string(worstRelative));
}

// C L̇ = D_ω ω: the lengths along R(s) = exp(s [ω]×) R, differentiated at s = 0.
TEST(JacobianDOmega, MatchesCentralDifferencesAlongAnAngularVelocity) {
  const double h = 1e-5;
  for (int n = 0; n < 300; ++n) {
    const Manipulator m = n < 100 ? paperManipulator() : randomManipulator();
    const Mat3 r = orientation(defaultParametrisation(), radians(randomAnglesDeg())).rotation;
    const Vec3 lengths = actuatorLengths(m, r);
    if (lengths.minCoeff() < 1.0) continue;
    const Vec3 omega = Vec3::Random().normalized();
    const auto rotated = [&](double s) {
      return actuatorLengths(m, Eigen::AngleAxisd(s, omega).toRotationMatrix() * r);
    };
    const Vec3 fd = (rotated(h) - rotated(-h)) / (2 * h);
    const Vec3 analytic = jacobianC(lengths).inverse() * jacobianDOmega(m, r) * omega;
    EXPECT_MATRIX_NEAR(analytic, fd, 1e-7 * std::max(1.0, analytic.cwiseAbs().maxCoeff()));
  }
}

TEST(JacobianDOmega, ComposedWithETimesGivesD) {
  for (const Parametrisation& c : parametrisations())
    for (int n = 0; n < 200; ++n) {
      const Manipulator m = randomManipulator();
      const Orientation o = orientation(c, radians(randomAnglesDeg()));
      const Mat3 d = jacobianD(m, o);
      EXPECT_MATRIX_NEAR(jacobianDOmega(m, o.rotation) * angularVelocityMap(o), d,
                         1e-12 * d.cwiseAbs().maxCoeff());
    }
}

// det D = det E · det D_ω for every parametrisation (D = D_ω E), and det E = cos θ2 for xyz and
// zyx (docs/MATHEMATICS.md, "Jacobians"); checked here with cos θ2 written out.
TEST(JacobianDOmega, DetDIsDetETimesDetDOmega) {
  for (const Parametrisation& c : parametrisations())
    for (int n = 0; n < 300; ++n) {
      const Manipulator m = n < 100 ? paperManipulator() : randomManipulator();
      const Orientation o = orientation(c, radians(randomAnglesDeg()));
      const Mat3 dOmega = jacobianDOmega(m, o.rotation);
      const double scale = dOmega.row(0).norm() * dOmega.row(1).norm() * dOmega.row(2).norm();
      EXPECT_NEAR(jacobianD(m, o).determinant(),
                  angularVelocityMap(o).determinant() * dOmega.determinant(), 1e-12 * scale)
          << c.name;
    }
}

TEST(JacobianDOmega, DetDIsCosTheta2TimesDetDOmegaForXyzAndZyx) {
  for (const char* name : {"xyz", "zyx"})
    for (int n = 0; n < 1000; ++n) {
      const Parametrisation& c = *findParametrisation(name);
      const Manipulator m = n < 300 ? paperManipulator() : randomManipulator();
      const Vec3 t = radians(randomAnglesDeg());
      const Orientation o = orientation(c, t);
      const Mat3 dOmega = jacobianDOmega(m, o.rotation);
      // Hadamard: |det| ≤ Π ‖row‖, the scale of the determinant's rounding.
      const double scale = dOmega.row(0).norm() * dOmega.row(1).norm() * dOmega.row(2).norm();
      EXPECT_NEAR(jacobianD(m, o).determinant(), std::cos(t[1]) * dOmega.determinant(),
                  1e-12 * scale)
          << c.name << " at " << t.transpose();
    }
}

// det D_ω is intrinsic: the same orientation reached through xyz or zyx angles gives the same
// value, while det D differs by the ratio of the conventions' cos θ2.
TEST(JacobianDOmega, DoesNotDependOnTheConvention) {
  const Manipulator m = paperManipulator();
  const Mat3 r = orientation(*findParametrisation("xyz"), radians(Vec3(30, 130, 230))).rotation;
  // zyx angles of r: R = Rz(θ3) Ry(θ2) Rx(θ1) → θ2 = −asin r20, θ1 = atan2(r21, r22), ...
  const Vec3 zyx(std::atan2(r(2, 1), r(2, 2)), -std::asin(r(2, 0)), std::atan2(r(1, 0), r(0, 0)));
  const Orientation other = orientation(*findParametrisation("zyx"), zyx);
  EXPECT_MATRIX_NEAR(other.rotation, r, 1e-14);
  EXPECT_NEAR(jacobianDOmega(m, other.rotation).determinant(), jacobianDOmega(m, r).determinant(),
              1e-12 * std::abs(jacobianDOmega(m, r).determinant()));
}

// The closed-form det E and its gradient, for every parametrisation, against det E read off
// ∂R/∂q (angularVelocityMap) and its central differences.
TEST(DetEAndGradient, MatchesTheAngularVelocityMapAndItsCentralDifferences) {
  const auto detE = [](const Parametrisation& c, const Vec3& q) {
    return angularVelocityMap(orientation(c, q)).determinant();
  };
  for (const Parametrisation& c : parametrisations())
    for (int n = 0; n < 200; ++n) {
      const Vec3 q = radians(randomAnglesDeg());
      const Parametrisation::DetEAndGradient d = c.detEAndGradient(q);
      EXPECT_NEAR(d.value, detE(c, q), 1e-13) << c.name << " at " << q.transpose();
      const double h = 1e-5;
      for (int j = 0; j < 3; ++j) {
        const Vec3 step = h * Vec3::Unit(j);
        const double difference = (detE(c, q + step) - detE(c, q - step)) / (2 * h);
        EXPECT_NEAR(d.gradient[j], difference, 1e-8) << c.name << " ∂/∂q" << j + 1;
      }
    }
}

// The rotation vector near r = 0, where the closed form's gradient cancels: the series,
// continuous with the closed form at the switch (θ = 0.05) and exact at 0 (det E = 1,
// gradient 0).
TEST(DetEAndGradient, RotationVectorIsSmoothThroughTheOrigin) {
  const Parametrisation& c = *findParametrisation("rotvec");
  EXPECT_EQ(c.detEAndGradient(Vec3::Zero()).value, 1.0);
  EXPECT_EQ(c.detEAndGradient(Vec3::Zero()).gradient, Vec3::Zero());
  const Vec3 axis = Vec3(1, -2, 2) / 3;
  // Far from 0: the closed forms in long double, 2 (1 − cos θ) / θ² and its derivative
  // 2 (θ sin θ − 2 (1 − cos θ)) / θ³, either side of the switch.
  for (long double theta : {0.0499999L, 0.0500001L, 0.3L}) {
    const Parametrisation::DetEAndGradient d = c.detEAndGradient(static_cast<double>(theta) * axis);
    const long double value = 2 * (1 - std::cos(theta)) / (theta * theta);
    const long double slope =
        2 * (theta * std::sin(theta) - 2 * (1 - std::cos(theta))) / (theta * theta * theta);
    EXPECT_NEAR(d.value, static_cast<double>(value), 1e-15);
    EXPECT_MATRIX_NEAR(d.gradient, static_cast<double>(slope) * axis, 1e-14);
  }
  // Near 0, 1 − θ²/12 + θ⁴/360 − …, the next term below 1e-28 at θ = 1e-4.
  const double theta = 1e-4, t2 = theta * theta;
  const Parametrisation::DetEAndGradient d = c.detEAndGradient(theta * axis);
  EXPECT_NEAR(d.value, 1 - t2 / 12 + t2 * t2 / 360, 1e-16);
  EXPECT_MATRIX_NEAR(d.gradient, (-1.0 / 6 + t2 / 90) * theta * axis, 1e-18);
}

}  // namespace
}  // namespace loci
