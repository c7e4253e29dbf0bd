/// @file test_sampling.cpp
/// @brief Plane grids and sampled fields against the per-pose kinematics (kinematics/pose.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "fields/sampling.hpp"
#include "kinematics/pose.hpp"

namespace loci {
namespace {

TEST(Plane, FreeAxesAreTheOtherTwoInIncreasingOrder) {
  Plane p;
  p.fixedAxis = 0;
  EXPECT_EQ(p.uAxis(), 1);
  EXPECT_EQ(p.vAxis(), 2);
  p.fixedAxis = 1;
  EXPECT_EQ(p.uAxis(), 0);
  EXPECT_EQ(p.vAxis(), 2);
  p.fixedAxis = 2;
  EXPECT_EQ(p.uAxis(), 0);
  EXPECT_EQ(p.vAxis(), 1);
  p.fixedDeg = 120;
  EXPECT_EQ(p.angles(10, 20), Vec3(10, 20, 120));
}

TEST(Plane, OneDegreeOverAFullTurnIs361By361) {
  Plane p;
  EXPECT_EQ(p.uCount(), 361);
  EXPECT_EQ(p.vCount(), 361);
  EXPECT_EQ(p.size(), 361u * 361u);
  EXPECT_DOUBLE_EQ(p.u(0), 0);
  EXPECT_DOUBLE_EQ(p.u(360), 360);
  EXPECT_DOUBLE_EQ(p.v(45), 45);
  p.uRange = {10, 20};
  p.stepDeg = 0.25;
  EXPECT_EQ(p.uCount(), 41);
  EXPECT_DOUBLE_EQ(p.u(40), 20);
}

// Each sample equals the per-pose functions (an independent path through kinematics/pose.cpp)
// to 1e-12 relative.
TEST(Sampling, AgreesWithThePerPoseFunctions) {
  for (const Parametrisation& c : parametrisations())
    for (int fixed = 0; fixed < 3; ++fixed) {
      Plane p;
      p.fixedAxis = fixed;
      p.fixedDeg = 37.5;
      p.stepDeg = 15;
      const SampledPlane s = samplePlane(paperManipulator(), c, p);
      for (int j = 0; j < p.vCount(); ++j)
        for (int i = 0; i < p.uCount(); ++i) {
          const std::size_t k = static_cast<std::size_t>(j) * p.uCount() + i;
          const PoseAnalysis pose = analysePose(paperManipulator(), c, p.angles(p.u(i), p.v(j)));
          const double detScale = std::abs(pose.dOmega.row(0).norm() * pose.dOmega.row(1).norm() *
                                           pose.dOmega.row(2).norm());
          EXPECT_NEAR(s[Field::DetD][k], pose.detD, 1e-12 * detScale);
          EXPECT_NEAR(s[Field::DetDOmega][k], pose.detDOmega, 1e-12 * detScale);
          EXPECT_NEAR(s[Field::DetE][k], pose.detE, 1e-12);
          for (int leg = 0; leg < 3; ++leg)
            EXPECT_NEAR(s[static_cast<Field>(static_cast<int>(Field::L1) + leg)][k],
                        pose.lengths[leg], 1e-12 * pose.lengths[leg]);
        }
    }
}

TEST(Sampling, TheCubeAgreesWithThePerPoseFunctions) {
  for (const Parametrisation& c : parametrisations()) {
    const std::vector<double> cube = sampleDetDCube(paperManipulator(), c, 30);
    ASSERT_EQ(cube.size(), 13u * 13u * 13u);
    for (int k = 0; k < 13; ++k)
      for (int j = 0; j < 13; ++j)
        for (int i = 0; i < 13; ++i) {
          const PoseAnalysis pose =
              analysePose(paperManipulator(), c, Vec3(30.0 * i, 30.0 * j, 30.0 * k));
          const double scale =
              pose.dOmega.row(0).norm() * pose.dOmega.row(1).norm() * pose.dOmega.row(2).norm();
          EXPECT_NEAR(cube[i + 13 * (j + 13 * k)], pose.detD, 1e-12 * scale)
              << c.name << " at " << 30 * i << ", " << 30 * j << ", " << 30 * k;
        }
  }
}

// A convention whose factors turn by combinations of angles (tilt-and-torsion's shape,
// Rz(θ1) Ry(θ2) Rz(θ3 − θ1)) takes the sampler's general path: it must agree too.
TEST(Sampling, AConventionOfCombinedAnglesAgreesWithThePerPoseFunctions) {
  const AxisProduct tiltTorsion{
      "tilt-torsion",
      "R = Rz(θ1) Ry(θ2) Rz(θ3 − θ1)",
      parametrisations()[0].get().coordinates,
      {{{Axis::Z, {1, 0, 0}}, {Axis::Y, {0, 1, 0}}, {Axis::Z, {-1, 0, 1}}}}};
  Plane p;
  p.fixedAxis = 1;
  p.fixedDeg = 40;
  p.stepDeg = 30;
  const SampledPlane s = samplePlane(paperManipulator(), tiltTorsion, p);
  for (int j = 0; j < p.vCount(); ++j)
    for (int i = 0; i < p.uCount(); ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * p.uCount() + i;
      const PoseAnalysis pose =
          analysePose(paperManipulator(), tiltTorsion, p.angles(p.u(i), p.v(j)));
      const double scale =
          pose.dOmega.row(0).norm() * pose.dOmega.row(1).norm() * pose.dOmega.row(2).norm();
      EXPECT_NEAR(s[Field::DetD][k], pose.detD, 1e-12 * scale);
      EXPECT_NEAR(s[Field::L2][k], pose.lengths[1], 1e-12 * pose.lengths[1]);
    }
}

TEST(Field, NamesRoundTrip) {
  for (Field f : kAllFields) EXPECT_EQ(fieldFromName(fieldName(f)), f);
  EXPECT_FALSE(fieldFromName("det_d").has_value());
  EXPECT_TRUE(isLength(Field::L2));
  EXPECT_FALSE(isLength(Field::DetE));
}

}  // namespace
}  // namespace loci
