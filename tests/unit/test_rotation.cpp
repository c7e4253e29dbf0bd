/// @file test_rotation.cpp
/// @brief R is a rotation; ∂R/∂θ_j and E agree with finite differences; the conventions are
/// the products the paper prints (eq. 4 and section 5).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kinematics/parametrisation.hpp"
#include "kinematics/rotation.hpp"
#include "test_support.hpp"

namespace loci {
namespace {

using test::randomAnglesDeg;

TEST(Parametrisation, KnownNamesAreFoundAndOthersAreNot) {
  ASSERT_NE(findParametrisation("xyz"), nullptr);
  ASSERT_NE(findParametrisation("zyx"), nullptr);
  EXPECT_EQ(findParametrisation("xyz")->name, "xyz");
  EXPECT_EQ(findParametrisation("XYZ"), nullptr);
  EXPECT_EQ(findParametrisation(""), nullptr);
  EXPECT_EQ(&defaultParametrisation(), findParametrisation("xyz"));
}

TEST(Parametrisation, EveryAngleOfAnAxisProductDrivesExactlyOneFactor) {
  int products = 0;
  for (const Parametrisation& c : parametrisations()) {
    const std::array<RotationFactor, 3>* factors = c.axisFactors();
    if (factors == nullptr) continue;
    ++products;
    if (c.name == "tilt-torsion") continue;  // φ turns two factors: Rz(φ) and Rz(σ − φ)
    for (int j = 0; j < 3; ++j) {
      int used = 0;
      for (const RotationFactor& f : *factors) used += f.weights[j] != 0;
      EXPECT_EQ(used, 1) << c.name << " θ" << j + 1;
    }
  }
  EXPECT_EQ(products, 25);  // all but the rotation vector
  EXPECT_EQ(findParametrisation("rotvec")->axisFactors(), nullptr);
}

TEST(Parametrisation, EveryOneHasANameAFormulaAndThreeCoordinates) {
  for (const Parametrisation& c : parametrisations()) {
    EXPECT_EQ(findParametrisation(c.name), &c);
    EXPECT_FALSE(c.formula.empty()) << c.name;
    for (const Coordinate& q : c.coordinates) {
      EXPECT_FALSE(q.key.empty()) << c.name;
      EXPECT_FALSE(q.label.empty()) << c.name;
      EXPECT_LT(q.defaultRangeDeg[0], q.defaultRangeDeg[1]) << c.name;
    }
  }
  EXPECT_EQ(parametrisations().size(), 26u);  // xyz, zyx, 22 more sequences, tilt-torsion, rotvec
  EXPECT_NE(parametrisationNames().find("tilt-torsion, rotvec, and intrinsic-abc or extrinsic-abc"),
            std::string::npos);
}

// The paper's names stay: xyz is intrinsic-xyz, zyx is extrinsic-xyz.
TEST(Parametrisation, ThePapersNamesAreAliasesOfTheirSequences) {
  EXPECT_EQ(findParametrisation("intrinsic-xyz"), findParametrisation("xyz"));
  EXPECT_EQ(findParametrisation("extrinsic-xyz"), findParametrisation("zyx"));
  EXPECT_EQ(findParametrisation("yxz"), nullptr);  // other sequences only by their full name
}

/// R_axis(angle) by Eigen's angle-axis rotation: an independent product.
Mat3 turn(char axis, double angle) {
  const Vec3 a = axis == 'x' ? Vec3::UnitX() : axis == 'y' ? Vec3::UnitY() : Vec3::UnitZ();
  return Eigen::AngleAxisd(angle, a).toRotationMatrix();
}

// All twelve sequences, both ways, against the products written out with angle-axis rotations:
// intrinsic-abc = R_a(θ1) R_b(θ2) R_c(θ3), extrinsic-abc = R_c(θ3) R_b(θ2) R_a(θ1).
TEST(Parametrisation, EverySequenceIsItsProductBothWays) {
  int checked = 0;
  for (const char* abc :
       {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"})
    for (const char* way : {"intrinsic-", "extrinsic-"}) {
      const Parametrisation* p = findParametrisation(std::string(way) + abc);
      ASSERT_NE(p, nullptr) << way << abc;
      for (int n = 0; n < 20; ++n) {
        const Vec3 t = radians(randomAnglesDeg());
        const Mat3 expected =
            way[0] == 'i' ? Mat3(turn(abc[0], t[0]) * turn(abc[1], t[1]) * turn(abc[2], t[2]))
                          : Mat3(turn(abc[2], t[2]) * turn(abc[1], t[1]) * turn(abc[0], t[0]));
        EXPECT_MATRIX_NEAR(orientation(*p, t).rotation, expected, 1e-14) << p->name;
        ++checked;
      }
    }
  EXPECT_EQ(checked, 480);
}

// Tilt and torsion (Bonev & Gosselin): R = Rz(φ) Ry(θ) Rz(σ − φ); at zero tilt the azimuth is
// lost (R = Rz(σ)), so det E = 0 there.
TEST(Parametrisation, TiltAndTorsionIsTheProductOfBonevAndGosselin) {
  const Parametrisation& p = *findParametrisation("tilt-torsion");
  EXPECT_EQ(p.coordinates[0].key, "phi");
  EXPECT_EQ(p.coordinates[2].label, "σ");
  for (int n = 0; n < 50; ++n) {
    const Vec3 t = radians(randomAnglesDeg());
    EXPECT_MATRIX_NEAR(orientation(p, t).rotation,
                       Mat3(turn('z', t[0]) * turn('y', t[1]) * turn('z', t[2] - t[0])), 1e-14);
  }
  EXPECT_NEAR(angularVelocityMap(orientation(p, radians(Vec3(40, 0, 70)))).determinant(), 0.0,
              1e-15);
  EXPECT_GT(std::abs(angularVelocityMap(orientation(p, radians(Vec3(40, 30, 70)))).determinant()),
            0.1);
}

// The paper's printed matrix (eq. 4), entry by entry.
TEST(Parametrisation, XyzIsThePapersEquation4) {
  for (int n = 0; n < 50; ++n) {
    const Vec3 t = radians(randomAnglesDeg());
    const double c1 = std::cos(t[0]), s1 = std::sin(t[0]), c2 = std::cos(t[1]), s2 = std::sin(t[1]),
                 c3 = std::cos(t[2]), s3 = std::sin(t[2]);
    Mat3 paper;
    paper << c2 * c3, -c2 * s3, s2,                                 //
        s1 * s2 * c3 + c1 * s3, -s1 * s2 * s3 + c1 * c3, -s1 * c2,  //
        -c1 * s2 * c3 + s1 * s3, c1 * s2 * s3 + s1 * c3, c1 * c2;
    EXPECT_MATRIX_NEAR(orientation(*findParametrisation("xyz"), t).rotation, paper, 1e-15);
  }
}

// The paper's printed roll-pitch-yaw matrix (section 5), entry by entry.
TEST(Parametrisation, ZyxIsThePapersRollPitchYaw) {
  for (int n = 0; n < 50; ++n) {
    const Vec3 t = radians(randomAnglesDeg());
    const double c1 = std::cos(t[0]), s1 = std::sin(t[0]), c2 = std::cos(t[1]), s2 = std::sin(t[1]),
                 c3 = std::cos(t[2]), s3 = std::sin(t[2]);
    Mat3 paper;
    paper << c2 * c3, s1 * s2 * c3 - c1 * s3, c1 * s2 * c3 + s1 * s3,  //
        c2 * s3, s1 * s2 * s3 + c1 * c3, c1 * s2 * s3 - s1 * c3,       //
        -s2, s1 * c2, c1 * c2;
    EXPECT_MATRIX_NEAR(orientation(*findParametrisation("zyx"), t).rotation, paper, 1e-15);
  }
}

TEST(Rotation, IsOrthonormalWithDeterminantOne) {
  for (const Parametrisation& c : parametrisations())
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
  for (const Parametrisation& c : parametrisations())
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
  for (const Parametrisation& c : parametrisations())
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

// det E = cos θ2 holds for the paper's two conventions (not for every parametrisation).
TEST(AngularVelocityMap, DeterminantIsCosTheta2ForXyzAndZyx) {
  for (const char* name : {"xyz", "zyx"})
    for (int n = 0; n < 200; ++n) {
      const Parametrisation& c = *findParametrisation(name);
      const Vec3 t = radians(randomAnglesDeg());
      EXPECT_NEAR(angularVelocityMap(orientation(c, t)).determinant(), std::cos(t[1]), 1e-14)
          << c.name;
    }
}

// Rodrigues' formula against Eigen's angle-axis rotation, an independent implementation.
TEST(RotationVector, IsTheRotationAboutRByItsLength) {
  const Parametrisation& c = *findParametrisation("rotvec");
  for (int n = 0; n < 200; ++n) {
    const Vec3 r = radians(randomAnglesDeg());
    const Mat3 expected = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
    EXPECT_MATRIX_NEAR(orientation(c, r).rotation, expected, 1e-14);
  }
  EXPECT_MATRIX_NEAR(orientation(c, Vec3::Zero()).rotation, Mat3::Identity(), 0.0);
  // A half turn about z: diag(−1, −1, 1).
  EXPECT_MATRIX_NEAR(orientation(c, Vec3(0, 0, std::numbers::pi)).rotation,
                     Vec3(-1, -1, 1).asDiagonal().toDenseMatrix(), 1e-15);
}

// det E for the rotation vector is that of the left Jacobian of SO(3), 2 (1 − cos θ) / θ²;
// it tends to 1 at r = 0 and vanishes at |r| = 360°, where the chart folds.
TEST(RotationVector, DeterminantOfEIsThatOfTheLeftJacobian) {
  const Parametrisation& c = *findParametrisation("rotvec");
  for (int n = 0; n < 200; ++n) {
    const Vec3 r = radians(randomAnglesDeg());
    const double theta = r.norm();
    EXPECT_NEAR(angularVelocityMap(orientation(c, r)).determinant(),
                2 * (1 - std::cos(theta)) / (theta * theta), 1e-13);
  }
  EXPECT_NEAR(angularVelocityMap(orientation(c, Vec3::Zero())).determinant(), 1.0, 1e-15);
  EXPECT_NEAR(angularVelocityMap(orientation(c, Vec3(0, 2 * std::numbers::pi, 0))).determinant(),
              0.0, 1e-15);
}

// The series used near r = 0 (θ < 1e-4 rad) and Rodrigues' formula past it: both against
// Eigen's angle-axis rotation and against each other across the threshold.
TEST(RotationVector, IsSmoothThroughTheSmallAngleSeries) {
  const Parametrisation& c = *findParametrisation("rotvec");
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  for (double theta : {1e-9, 1e-6, 0.9999e-4, 1.0001e-4, 1e-3}) {
    const Mat3 expected = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
    EXPECT_MATRIX_NEAR(orientation(c, theta * axis).rotation, expected, 2e-16) << theta;
  }
  const Orientation below = orientation(c, 0.99999e-4 * axis);
  const Orientation above = orientation(c, 1.00001e-4 * axis);
  // The true change over Δθ = 2e-9 is at most about Δθ; rounding in the closed form ε/θ ~ 1e-12.
  for (int j = 0; j < 3; ++j) EXPECT_MATRIX_NEAR(below.derivative[j], above.derivative[j], 4e-9);
  // At r = 0, ∂R/∂r_j = [e_j]×.
  const Orientation zero = orientation(c, Vec3::Zero());
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      EXPECT_MATRIX_NEAR(zero.derivative[j] * Vec3::Unit(i), Vec3::Unit(j).cross(Vec3::Unit(i)),
                         0.0);
}

}  // namespace
}  // namespace loci
