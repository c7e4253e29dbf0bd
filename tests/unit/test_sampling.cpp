/// @file test_sampling.cpp
/// @brief Plane grids and sampled fields against the per-pose kinematics (kinematics/pose.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "family_designs.hpp"
#include "fields/sampling.hpp"
#include "kinematics/families/gough_stewart.hpp"
#include "kinematics/families/planar_3rpr.hpp"
#include "kinematics/pose.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

TEST(Plane, FreeAxesAreTheOtherTwoInIncreasingOrder) {
  Plane p;
  p.fix(0, 0);
  EXPECT_EQ(p.uAxis(), 1);
  EXPECT_EQ(p.vAxis(), 2);
  p.fix(1, 0);
  EXPECT_EQ(p.uAxis(), 0);
  EXPECT_EQ(p.vAxis(), 2);
  p.fix(2, 120);
  EXPECT_EQ(p.uAxis(), 0);
  EXPECT_EQ(p.vAxis(), 1);
  EXPECT_EQ(p.fixedAxis(), 2);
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
  p.step = 0.25;
  EXPECT_EQ(p.uCount(), 41);
  EXPECT_DOUBLE_EQ(p.u(40), 20);
}

// Each sample equals the per-pose functions (an independent path through kinematics/pose.cpp)
// to 1e-12 relative.
TEST(Sampling, AgreesWithThePerPoseFunctions) {
  for (const Parametrisation& c : parametrisations())
    for (int fixed = 0; fixed < 3; ++fixed) {
      Plane p;
      p.fix(fixed, 37.5);
      p.step = 15;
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
    Volume cube;
    cube.step.fill(30);
    std::vector<double> values(cube.size());
    sampleVolume(paperManipulator(), c, cube, Field::DetD, values);
    ASSERT_EQ(values.size(), 13u * 13u * 13u);
    for (int k = 0; k < 13; ++k)
      for (int j = 0; j < 13; ++j)
        for (int i = 0; i < 13; ++i) {
          const PoseAnalysis pose =
              analysePose(paperManipulator(), c, Vec3(30.0 * i, 30.0 * j, 30.0 * k));
          const double scale =
              pose.dOmega.row(0).norm() * pose.dOmega.row(1).norm() * pose.dOmega.row(2).norm();
          EXPECT_NEAR(values[i + 13 * (j + 13 * k)], pose.detD, 1e-12 * scale)
              << c.name << " at " << 30 * i << ", " << 30 * j << ", " << 30 * k;
        }
  }
}

// A volume of unequal ranges and steps samples every field asked for, at (q1_i, q2_j, q3_k), index
// i + n1 (j + n2 k), and leaves the others empty.
TEST(Sampling, AVolumeSamplesTheFieldsAskedForAtItsGridPoints) {
  Volume v;
  v.ranges = {{{-30, 30}, {100, 160}, {200, 350}}};
  v.step = {10, 15, 10};  // q2 at its own step: 5 samples
  ASSERT_EQ(v.count(0), 7);
  ASSERT_EQ(v.count(1), 5);
  ASSERT_EQ(v.count(2), 16);
  const std::array fields{Field::L2, Field::DetDOmegaNormalised};
  for (const Parametrisation& c : parametrisations()) {
    const SampledVolume s = sampleVolume(paperManipulator(), c, v, fields);
    EXPECT_TRUE(s[Field::DetD].empty());
    ASSERT_EQ(s[Field::L2].size(), v.size());
    for (int k = 0; k < v.count(2); k += 5)
      for (int j = 0; j < v.count(1); j += 2)
        for (int i = 0; i < v.count(0); i += 3) {
          const Vec3 q(v.coordinate(0, i), v.coordinate(1, j), v.coordinate(2, k));
          const PoseAnalysis pose = analysePose(paperManipulator(), c, q);
          const std::size_t at = i + v.count(0) * (j + v.count(1) * static_cast<std::size_t>(k));
          EXPECT_NEAR(s[Field::L2][at], pose.lengths[1], 1e-12 * pose.lengths[1]) << c.name;
          EXPECT_NEAR(s[Field::DetDOmegaNormalised][at],
                      normalizedDetDOmega(paperManipulator(), pose.detDOmega), 1e-12)
              << c.name;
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
  p.fix(1, 40);
  p.step = 30;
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

TEST(Field, NamesRoundTripAndTheTableIsInEnumOrder) {
  for (Field f : kAllFields) {
    EXPECT_EQ(fieldFromName(fieldName(f)), f);
    EXPECT_EQ(describe(f).id, f);
    EXPECT_FALSE(describe(f).label.empty());
    EXPECT_FALSE(describe(f).meaning.empty());
  }
  EXPECT_EQ(fieldDescriptors().size(), kAllFields.size());
  EXPECT_FALSE(fieldFromName("det_d").has_value());
  EXPECT_EQ(fieldNames(),
            "det_D, det_D_omega, det_E, L1, L2, L3, det_D_omega_normalised, det_C, L4, L5, L6, "
            "reach");
}

// The per-pose value of each field against the kinematics of kinematics/pose.hpp, written out
// field by field here: a new field without a case here fails.
double expectedValue(Field f, const Manipulator& m, const PoseAnalysis& p) {
  switch (f) {
    case Field::DetD:
      return p.detD;
    case Field::DetDOmega:
      return p.detDOmega;
    case Field::DetE:
      return p.detE;
    case Field::L1:
    case Field::L2:
    case Field::L3:
      return p.lengths[static_cast<int>(f) - static_cast<int>(Field::L1)];
    case Field::DetDOmegaNormalised:
      return normalizedDetDOmega(m, p.detDOmega);
    case Field::DetC:
      return p.detC;
    case Field::L4:
    case Field::L5:
    case Field::L6:
    case Field::Reach:
      break;  // the paper's family has three legs and no working modes: not sampled (below)
  }
  ADD_FAILURE() << "no expected value for field " << fieldName(f);
  return std::nan("");
}

// Every field of the table, sampled on a plane (fast kernel for axis products, the per-pose
// path for the rotation vector), against the kinematics: no field is left unfilled.
TEST(Sampling, EveryFieldOfTheTableIsFilledWithItsValue) {
  const Manipulator m = paperManipulator();
  for (const Parametrisation& c : parametrisations()) {
    Plane p;
    p.fix(1, 77);
    p.step = 40;
    const SampledPlane s = samplePlane(m, c, p);
    for (Field f : kAllFields) {
      if (describe(f).leg > 3 || f == Field::Reach) {
        EXPECT_TRUE(s[f].empty()) << fieldName(f) << " of a design with three legs";
        continue;
      }
      ASSERT_EQ(s[f].size(), p.size()) << fieldName(f);
      double maxAbs = 0;
      for (int j = 0; j < p.vCount(); ++j)
        for (int i = 0; i < p.uCount(); ++i) {
          const PoseAnalysis pose = analysePose(m, c, p.angles(p.u(i), p.v(j)));
          const double expected = expectedValue(f, m, pose);
          const double sampled = s[f][static_cast<std::size_t>(j) * p.uCount() + i];
          maxAbs = std::max(maxAbs, std::abs(sampled));
          const double scale = describe(f).usesLengths ? expected
                               : f == Field::DetDOmegaNormalised || f == Field::DetE
                                   ? 1.0
                                   : detDOmegaBound(m);
          EXPECT_NEAR(sampled, expected, 1e-12 * std::abs(scale)) << c.name << " " << fieldName(f);
          EXPECT_NEAR(evaluateField(f, m, c, p.angles(p.u(i), p.v(j))), expected,
                      1e-12 * std::abs(scale))
              << c.name << " " << fieldName(f);
        }
      EXPECT_GT(maxAbs, 0) << c.name << " " << fieldName(f) << " sampled as zero everywhere";
    }
  }
}

// Hadamard's inequality: the normalised determinant stays within [−1, 1], for any design.
TEST(Field, TheNormalisedDeterminantIsWithinMinusOneAndOne) {
  for (int n = 0; n < 50; ++n) {
    Manipulator m = paperManipulator();
    for (int i = 0; i < 3; ++i) {
      m.base[i] = 500 * Vec3::Random();
      m.platform[i] = 500 * Vec3::Random();
    }
    const SampledPlane s = samplePlane(m, defaultParametrisation(), Plane{.step = 20});
    for (double x : s[Field::DetDOmegaNormalised]) {
      EXPECT_LE(std::abs(x), 1.0);
    }
  }
}

}  // namespace
}  // namespace loci

namespace loci {
namespace {

using test::generalHexapod;
using test::merlet;

// The samplers of the other families (a row along a position, where the orientation stays,
// and a row along an angle) against their per-pose kinematics (analyseMechanismPose), field by
// field, to 1e-12 of each field's scale.
TEST(Sampling, TheOtherFamiliesFieldsAreTheirPerPoseKinematics) {
  const Parametrisation& zyx = *findParametrisation("zyx");
  struct Case {
    std::unique_ptr<Mechanism> mechanism;
    Plane plane;
  };
  std::vector<Case> cases;
  for (const std::array<int, 2> axes : {std::array{0, 4}, std::array{5, 2}}) {
    Plane p;
    p.coordinateCount = 6;
    p.axes = axes;
    p.at = {10, -20, 380, 7, -4, 12};
    p.uRange = axes[0] < 3 ? std::array{-100.0, 100.0} : std::array{-60.0, 60.0};
    p.vRange = axes[1] < 3 ? std::array{300.0, 460.0} : std::array{-30.0, 30.0};
    p.step = axes[0] < 3 ? 20 : 15;
    p.vStep = axes[1] < 3 ? 40 : 10;
    cases.push_back({generalHexapod(), p});
  }
  for (const std::array<int, 2> axes : {std::array{0, 1}, std::array{2, 0}}) {
    Plane p;
    p.coordinateCount = 3;
    p.axes = axes;
    p.at = {5, 5, 20};
    p.uRange = axes[0] < 2 ? std::array{-5.0, 15.0} : std::array{-180.0, 180.0};
    p.vRange = {-5, 15};
    p.step = axes[0] < 2 ? 2 : 30;
    p.vStep = 2;
    cases.push_back({merlet(), p});
  }
  for (const Case& c : cases) {
    const Mechanism& m = *c.mechanism;
    const Plane& p = c.plane;
    const SampledPlane s = samplePlane(m, zyx, p);
    const int legs = static_cast<int>(m.actuators().size());
    for (Field f : kAllFields)
      EXPECT_EQ(s[f].size(), hasField(m, f) ? p.size() : 0u) << fieldName(f);
    for (int j = 0; j < p.vCount(); ++j)
      for (int i = 0; i < p.uCount(); ++i) {
        const std::array<double, kMaxDof> q = p.coordinates(p.u(i), p.v(j));
        const MechanismPoseAnalysis a =
            analyseMechanismPose(m, zyx, PoseVector::Map(q.data(), p.coordinateCount));
        double bound = 1;  // Hadamard's: the scale of det D_ω's rounding
        for (int r = 0; r < legs; ++r) bound *= a.kinematics.dOmega.row(r).norm();
        const std::size_t k = static_cast<std::size_t>(j) * p.uCount() + i;
        const std::string where = std::string(m.family()) + " at sample " + std::to_string(k);
        EXPECT_NEAR(s[Field::DetDOmega][k], a.kinematics.detDOmega, 1e-12 * bound) << where;
        EXPECT_NEAR(s[Field::DetD][k], a.detD, 1e-12 * bound) << where;
        EXPECT_NEAR(s[Field::DetE][k], a.detE, 1e-12) << where;
        EXPECT_NEAR(s[Field::DetDOmegaNormalised][k], a.normalised, 1e-12) << where;
        EXPECT_NEAR(s[Field::DetC][k], a.kinematics.detC, 1e-12 * std::abs(a.kinematics.detC))
            << where;
        for (int leg = 0; leg < legs; ++leg)
          EXPECT_NEAR(s[kAllFields[leg < 3 ? 3 + leg : 5 + leg]][k], a.kinematics.actuators[leg],
                      1e-12 * a.kinematics.actuators[leg])
              << where << " L" << leg + 1;
      }
  }
}

}  // namespace
}  // namespace loci
