/// @file test_mechanisms.cpp
/// @brief The mechanism families (kinematics/mechanism.hpp): one conformance suite that every
/// row of the family table passes (the Jacobians against central differences of the inverse
/// kinematics, the normalised determinant's range and unit, forward kinematics against inverse),
/// then each family against the published closed forms (issue 22, part B).
#include "kinematics/mechanism.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>

#include "family_designs.hpp"
#include "kinematics/families/gough_stewart.hpp"
#include "kinematics/families/planar_3rpr.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/manipulator.hpp"

namespace loci {
namespace {

using test::generalHexapodInput;
using test::merletInput;
using test::onCircle;
using test::vectorOf;

DesignInput paperInput() {
  const Manipulator m = paperManipulator();
  DesignInput in;
  in.points["base"] = {m.base.begin(), m.base.end()};
  in.points["platform"] = {m.platform.begin(), m.platform.end()};
  return in;
}

/// A design of each family, and poses (coordinates) to try it at.
struct FamilyCase {
  std::string family;
  DesignInput input;
  std::vector<PoseVector> poses;
};

std::vector<FamilyCase> familyCases() {
  return {
      {"spherical-3ups",
       paperInput(),
       {vectorOf({30, 130, 230}), vectorOf({10, 20, 30}), vectorOf({200, 75, 310})}},
      {"planar-3rpr",
       merletInput(),
       {vectorOf({5, 5, 0}), vectorOf({3.2, 6.1, -40}), vectorOf({4, 2, 25})}},
      {"gough-stewart",
       generalHexapodInput(),
       {vectorOf({10, -20, 420, 5, -8, 12}), vectorOf({-40, 30, 380, 20, 10, -30}),
        vectorOf({0, 0, 500, 0, 0, 0})}},
  };
}

std::unique_ptr<Mechanism> make(const FamilyCase& c) {
  const MechanismFamily* family = findMechanismFamily(c.family);
  EXPECT_NE(family, nullptr) << c.family;
  return family->make(c.input);
}

TEST(MechanismFamilies, TheTableHasEveryFamilyOnceThePapersFirst) {
  ASSERT_GE(mechanismFamilies().size(), 3u);
  EXPECT_EQ(mechanismFamilies()[0].name, "spherical-3ups");
  for (const FamilyCase& c : familyCases()) {
    const MechanismFamily* f = findMechanismFamily(c.family);
    ASSERT_NE(f, nullptr) << c.family;
    EXPECT_EQ(make(c)->family(), c.family);
  }
  EXPECT_EQ(findMechanismFamily("hexapod"), nullptr);
  EXPECT_EQ(mechanismFamilyNames(),
            "\"spherical-3ups\", \"planar-3rpr\", \"gough-stewart\", \"spherical-3rrr\"");
}

TEST(MechanismFamilies, EveryFamilyNamesItsCoordinatesAndActuators) {
  const Parametrisation& xyz = *findParametrisation("xyz");
  for (const FamilyCase& c : familyCases()) {
    const auto m = make(c);
    EXPECT_EQ(static_cast<int>(m->coordinates(xyz).size()), m->dof()) << c.family;
    EXPECT_EQ(static_cast<int>(m->actuators().size()), m->dof()) << c.family;
  }
  const auto hexapod = make(familyCases()[2]);
  std::string names;
  for (const Quantity& q : hexapod->coordinates(xyz)) names += q.name + " ";
  EXPECT_EQ(names, "x y z theta1 theta2 theta3 ");
  const auto planar = make(familyCases()[1]);
  EXPECT_EQ(planar->coordinates(xyz)[2].name, "phi");
  EXPECT_EQ(planar->coordinates(xyz)[2].unit, Unit::Degree);
}

// C q̇ = D_ω t with t = E ċ: both sides from central differences of the inverse kinematics
// along every coordinate (h = 1e-5 of a mm or a degree), at every pose of every family.
TEST(MechanismFamilies, TheJacobiansAgreeWithCentralDifferencesOfTheInverseKinematics) {
  const Parametrisation& xyz = *findParametrisation("xyz");
  for (const FamilyCase& c : familyCases()) {
    const auto m = make(c);
    for (const PoseVector& q : c.poses) {
      const PoseAndRates at = m->poseOf(xyz, q);
      const PoseKinematics k = m->kinematics(at.pose);
      for (int j = 0; j < m->dof(); ++j) {
        const double h = 1e-5;
        PoseVector up = q, down = q;
        up[j] += h;
        down[j] -= h;
        const PoseVector qDot = (m->kinematics(m->poseOf(xyz, up).pose).actuators -
                                 m->kinematics(m->poseOf(xyz, down).pose).actuators) /
                                (2 * h);
        // ċ_j = 1 per unit of the coordinate: degrees are π/180 radians.
        const double perUnit =
            m->coordinates(xyz)[j].unit == Unit::Degree ? std::numbers::pi / 180 : 1.0;
        const PoseVector predicted = k.dOmega * at.e.col(j) * perUnit;
        const PoseVector actual = k.c * qDot;
        EXPECT_LE((predicted - actual).norm(), 1e-6 * (1 + actual.norm()))
            << c.family << " at pose " << q.transpose() << ", coordinate " << j;
      }
    }
  }
}

// det_D_omega_normalised: in [−1, 1] at random poses, and the same when every length of the
// design is given in another unit (× 1000: µm).
TEST(MechanismFamilies, TheNormalisedDeterminantIsWithinOneAndFreeOfTheUnit) {
  const Parametrisation& xyz = *findParametrisation("xyz");
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-180, 180), offset(-1, 1);
  for (const FamilyCase& c : familyCases()) {
    const auto m = make(c);
    DesignInput scaledInput = c.input;
    for (auto& [key, points] : scaledInput.points)
      for (Vec3& p : points) p *= 1000;
    for (auto& [key, value] : scaledInput.numbers) value *= 1000;
    const auto scaled = findMechanismFamily(c.family)->make(scaledInput);
    for (int n = 0; n < 200; ++n) {
      PoseVector q = c.poses[0];
      for (int j = 0; j < m->dof(); ++j)
        q[j] += m->coordinates(xyz)[j].unit == Unit::Degree ? angle(random) : 50 * offset(random);
      const Pose pose = m->poseOf(xyz, q).pose;
      const double value = m->normalisedDetDOmega(pose);
      EXPECT_LE(std::abs(value), 1.0 + 1e-12) << c.family;
      PoseVector qScaled = q;
      for (int j = 0; j < m->dof(); ++j)
        if (m->coordinates(xyz)[j].unit == Unit::Millimetre) qScaled[j] *= 1000;
      EXPECT_NEAR(scaled->normalisedDetDOmega(scaled->poseOf(xyz, qScaled).pose), value, 1e-12)
          << c.family;
    }
  }
}

// Where a family has forward kinematics, the lengths of a pose lead back to it among the modes.
TEST(MechanismFamilies, ForwardKinematicsFindsThePoseOfItsLengths) {
  const Parametrisation& xyz = *findParametrisation("xyz");
  for (const FamilyCase& c : familyCases()) {
    const auto m = make(c);
    if (!m->capabilities().forwardKinematics) {
      EXPECT_THROW(m->assemblyModes(xyz, PoseVector::Zero(m->dof())), std::logic_error);
      continue;
    }
    for (const PoseVector& q : c.poses) {
      const PoseVector lengths = m->kinematics(m->poseOf(xyz, q).pose).actuators;
      bool found = false;
      for (const PoseVector& mode : m->assemblyModes(xyz, lengths)) {
        // The same pose: the same rotation and position (coordinates may wrap).
        const Pose a = m->poseOf(xyz, mode).pose, b = m->poseOf(xyz, q).pose;
        if ((a.rotation - b.rotation).norm() < 1e-7 && (a.position - b.position).norm() < 1e-7)
          found = true;
        EXPECT_LE((m->kinematics(a).actuators - lengths).cwiseAbs().maxCoeff(), 1e-9) << c.family;
      }
      EXPECT_TRUE(found) << c.family << " at " << q.transpose();
    }
  }
}

// The paper's family is today's code: the same D_ω rows 2 (A_i × R B_i)ᵀ and the same
// normalisation (Π 2 |A_i| |B_i|).
TEST(Spherical3Ups, IsThePapersManipulator) {
  const Parametrisation& xyz = *findParametrisation("xyz");
  const auto m = findMechanismFamily("spherical-3ups")->makeDefault();
  const Pose pose = m->poseOf(xyz, vectorOf({30, 130, 230})).pose;
  const Mat3 d = jacobianDOmega(paperManipulator(), pose.rotation);
  EXPECT_EQ((m->kinematics(pose).dOmega - d).norm(), 0);
  // The paper's check pose: det D_ω ≈ −8.1e15 mm⁶, normalised by Π 2|A_i||B_i|.
  double bound = 1;
  for (int i = 0; i < 3; ++i)
    bound *= 2 * paperManipulator().base[i].norm() * paperManipulator().platform[i].norm();
  EXPECT_DOUBLE_EQ(m->normalisedDetDOmega(pose), d.determinant() / bound);
}

// Merlet's example (ALIAS manual): L² = 50, 26, 25 has exactly two real assembly modes,
// (5, 5, 0°) and (3.369707132, 6.216516219, −46.225285980°).
TEST(Planar3Rpr, ForwardKinematicsGivesMerletsTwoModes) {
  const auto m = findMechanismFamily("planar-3rpr")->make(merletInput());
  const Parametrisation& xyz = *findParametrisation("xyz");
  const std::vector<PoseVector> modes =
      m->assemblyModes(xyz, vectorOf({std::sqrt(50.0), std::sqrt(26.0), 5}));
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_NEAR(modes[0][0], 5, 1e-7);
  EXPECT_NEAR(modes[0][1], 5, 1e-7);
  EXPECT_NEAR(modes[0][2], 0, 1e-7);
  EXPECT_NEAR(modes[1][0], 3.369707132, 1e-7);
  EXPECT_NEAR(modes[1][1], 6.216516219, 1e-7);
  EXPECT_NEAR(modes[1][2], -46.225285980, 1e-7);
}

// Forward kinematics where the method is at its edges: a mode at φ = 180° (t = tan(φ/2) at
// infinity), a pose on the singularity where two modes meet (a double root), and lengths of an
// architecturally singular design, which leave a continuum of poses (refused, not sampled).
TEST(Planar3Rpr, ForwardKinematicsAtAHalfTurnASingularityAndAContinuum) {
  const auto m = findMechanismFamily("planar-3rpr")->make(merletInput());
  const Parametrisation& xyz = *findParametrisation("xyz");
  const auto lengthsAt = [&](double x, double y, double phi) {
    return m->kinematics(m->poseOf(xyz, vectorOf({x, y, phi})).pose).actuators;
  };
  const auto hasMode = [&](const std::vector<PoseVector>& modes, double x, double y, double phi,
                           double tolerance) {
    return std::any_of(modes.begin(), modes.end(), [&](const PoseVector& q) {
      return std::abs(q[0] - x) <= tolerance && std::abs(q[1] - y) <= tolerance &&
             std::abs(std::remainder(q[2] - phi, 360.0)) <= tolerance;
    });
  };
  const std::vector<PoseVector> halfTurn = m->assemblyModes(xyz, lengthsAt(6, 7, 180));
  EXPECT_TRUE(hasMode(halfTurn, 6, 7, 180, 1e-7)) << halfTurn.size() << " modes";
  for (const PoseVector& q : halfTurn) EXPECT_GT(q[2], -180);  // φ in (−180°, 180°]
  // On the conic det D_ω = 0 at φ = 30°, y = 5: the root in x of the quadratic through three
  // values of det D_ω (exact: it is quadratic in x), then polished by bisection.
  const auto det = [&](double x) {
    return m->kinematics(m->poseOf(xyz, vectorOf({x, 5, 30})).pose).detDOmega;
  };
  const double f0 = det(0), f1 = det(1), f2 = det(2);
  const double a = 0.5 * (f2 - 2 * f1 + f0), b = f1 - f0 - a, c0 = f0;
  ASSERT_GT(b * b - 4 * a * c0, 0);
  double x = (-b + std::sqrt(b * b - 4 * a * c0)) / (2 * a);
  EXPECT_LE(std::abs(det(x)), 1e-9 * (std::abs(f0) + std::abs(f1) + std::abs(f2)));
  const std::vector<PoseVector> singular = m->assemblyModes(xyz, lengthsAt(x, 5, 30));
  EXPECT_TRUE(hasMode(singular, x, 5, 30, 1e-5)) << singular.size() << " modes";
  // Architecturally singular: every leg meets the platform at one point; any lengths a pose has
  // are had by a continuum of turns about it.
  DesignInput one = merletInput();
  one.points["platform"] = {Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(1, 1, 0)};
  const auto pivot = findMechanismFamily("planar-3rpr")->make(one);
  const PoseVector lengths =
      pivot->kinematics(pivot->poseOf(xyz, vectorOf({4, 3, 20})).pose).actuators;
  EXPECT_THROW(pivot->assemblyModes(xyz, lengths), std::runtime_error);
}

/// The residual of a least-squares fit of `values` by the monomials `basis` of the points,
/// over the values' largest magnitude.
double relativeFitResidual(const Eigen::MatrixXd& basis, const Eigen::VectorXd& values) {
  const Eigen::VectorXd coefficients = basis.colPivHouseholderQr().solve(values);
  return (basis * coefficients - values).cwiseAbs().maxCoeff() / values.cwiseAbs().maxCoeff();
}

/// The monomials x^a y^b z^c of total degree ≤ `degree` at p (z's only if `spatial`).
Eigen::RowVectorXd monomials(const Vec3& p, int degree, bool spatial) {
  std::vector<double> row;
  for (int a = 0; a <= degree; ++a)
    for (int b = 0; a + b <= degree; ++b)
      for (int c = 0; a + b + c <= degree && (spatial || c == 0); ++c)
        row.push_back(std::pow(p[0], a) * std::pow(p[1], b) * std::pow(p[2], c));
  return Eigen::Map<Eigen::RowVectorXd>(row.data(), static_cast<Eigen::Index>(row.size()));
}

// At a fixed φ, det D_ω is a quadratic polynomial in (x, y), so its zero set is a conic
// (Sefrioui & Gosselin 1995): six coefficients fit it at 60 poses to 1e-9, five (a line's
// and a parabola's worth, degree 1 and x²) do not.
TEST(Planar3Rpr, AtAFixedTurnTheDeterminantIsAQuadraticInThePosition) {
  const auto m = findMechanismFamily("planar-3rpr")->make(merletInput());
  const Parametrisation& xyz = *findParametrisation("xyz");
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-15, 15);
  for (const double phi : {0.0, 30.0, -75.0}) {
    Eigen::MatrixXd quadratic(60, 6), linear(60, 3);
    Eigen::VectorXd values(60);
    for (int n = 0; n < 60; ++n) {
      const Vec3 p(coordinate(random), coordinate(random), 0);
      values[n] = m->kinematics(m->poseOf(xyz, vectorOf({p[0], p[1], phi})).pose).detDOmega;
      quadratic.row(n) = monomials(p, 2, false);
      linear.row(n) = monomials(p, 1, false);
    }
    EXPECT_LE(relativeFitResidual(quadratic, values), 1e-9) << "phi " << phi;
    EXPECT_GE(relativeFitResidual(linear, values), 1e-3) << "phi " << phi;
  }
}

// At a fixed orientation, det D_ω of a general hexapod is a cubic polynomial in (x, y, z)
// (Mayer St-Onge & Gosselin 2000): 20 coefficients fit it at 120 positions to 1e-9; the 10 of
// a quadric do not.
TEST(GoughStewart, AtAFixedOrientationTheDeterminantIsACubicInThePosition) {
  const auto m = findMechanismFamily("gough-stewart")->make(generalHexapodInput());
  const Parametrisation& xyz = *findParametrisation("xyz");
  std::mt19937 random(13);
  std::uniform_real_distribution<double> across(-150, 150), height(300, 600);
  Eigen::MatrixXd cubic(120, 20), quadric(120, 10);
  Eigen::VectorXd values(120);
  for (int n = 0; n < 120; ++n) {
    const Vec3 p(across(random), across(random), height(random));
    values[n] =
        m->kinematics(m->poseOf(xyz, vectorOf({p[0], p[1], p[2], 12, -7, 25})).pose).detDOmega;
    cubic.row(n) = monomials(p / 100, 3, true);
    quadric.row(n) = monomials(p / 100, 2, true);
  }
  EXPECT_LE(relativeFitResidual(cubic, values), 1e-9);
  EXPECT_GE(relativeFitResidual(quadric, values), 1e-3);
}

// A planar base and platform: at zero orientation det D_ω = k z³, the same at every (x, y);
// tilted, the loci in a plane z = const are a conic (a quadratic in x, y).
TEST(GoughStewart, APlanarDesignIsCubicInHeightAloneUntiltedAndAConicTilted) {
  DesignInput in;
  in.points["base"] = onCircle(300, {10, 110, 130, 230, 250, 350});
  in.points["platform"] = onCircle(150, {50, 70, 170, 190, 290, 310});
  const auto m = findMechanismFamily("gough-stewart")->make(in);
  const Parametrisation& xyz = *findParametrisation("xyz");
  const auto det = [&](double x, double y, double z, double a, double b, double c) {
    return m->kinematics(m->poseOf(xyz, vectorOf({x, y, z, a, b, c})).pose).detDOmega;
  };
  const double k = det(0, 0, 400, 0, 0, 0) / std::pow(400.0, 3);
  ASSERT_NE(k, 0);
  for (const auto& [x, y, z] : std::vector<std::array<double, 3>>{
           {0, 0, 250}, {80, -40, 400}, {-120, 60, 520}, {30, 90, 310}})
    EXPECT_NEAR(det(x, y, z, 0, 0, 0), k * z * z * z, 1e-9 * std::abs(k * z * z * z));
  std::mt19937 random(17);
  std::uniform_real_distribution<double> across(-150, 150);
  Eigen::MatrixXd conic(60, 6), line(60, 3);
  Eigen::VectorXd values(60);
  for (int n = 0; n < 60; ++n) {
    const Vec3 p(across(random), across(random), 0);
    values[n] = det(p[0], p[1], 420, 15, -10, 5);
    conic.row(n) = monomials(p / 100, 2, false);
    line.row(n) = monomials(p / 100, 1, false);
  }
  EXPECT_LE(relativeFitResidual(conic, values), 1e-9);
  EXPECT_GE(relativeFitResidual(line, values), 1e-3);
}

// The semi-regular hexapod (Fichter 1986): base joints in pairs about 0°, 120°, 240°, platform
// joints in pairs about 60°, 180°, 300°, each leg from a base pair to a neighbouring platform
// pair; singular at ±90° of torsion about the vertical at every height, and not at 0° or 45°.
TEST(GoughStewart, TheSemiRegularDesignIsSingularAtNinetyDegreesOfTorsion) {
  const DesignInput in = test::semiRegularInput();
  const auto m = findMechanismFamily("gough-stewart")->make(in);
  // xyz: R = Rx(θ1) Ry(θ2) Rz(θ3), so θ3 alone is a torsion about the vertical.
  const Parametrisation& xyz = *findParametrisation("xyz");
  const auto normalised = [&](double z, double torsion) {
    return m->normalisedDetDOmega(m->poseOf(xyz, vectorOf({0, 0, z, 0, 0, torsion})).pose);
  };
  for (const double z : {150.0, 300.0, 450.0, 700.0}) {
    for (const double torsion : {90.0, -90.0})
      EXPECT_LE(std::abs(normalised(z, torsion)), 1e-12) << "z " << z << ", torsion " << torsion;
    for (const double torsion : {0.0, 45.0, 80.0})
      EXPECT_GE(std::abs(normalised(z, torsion)), 1e-3) << "z " << z << ", torsion " << torsion;
  }
}

// Base points on a conic and platform points its projective image (here a linear one, the
// circle onto an ellipse): architecturally singular, singular at every pose (Röschel & Mick
// 1998); the general design is not.
TEST(GoughStewart, ADesignOnAConicAndItsProjectiveImageIsArchitecturallySingular) {
  DesignInput in;
  in.points["base"] = onCircle(300, {0, 50, 130, 170, 250, 310});
  for (const Vec3& a : in.points["base"])
    in.points["platform"].push_back(Vec3(0.5 * a[0], 0.3 * a[1] + 0.1 * a[0], 0));
  const auto singular = findMechanismFamily("gough-stewart")->make(in);
  EXPECT_TRUE(singular->architecturalSingularity().has_value());
  const Parametrisation& xyz = *findParametrisation("xyz");
  EXPECT_LE(std::abs(singular->normalisedDetDOmega(
                singular->poseOf(xyz, vectorOf({20, -30, 400, 10, 20, 30})).pose)),
            1e-12);
  EXPECT_FALSE(findMechanismFamily("gough-stewart")
                   ->make(generalHexapodInput())
                   ->architecturalSingularity()
                   .has_value());
}

// A 3-RPR whose legs all meet the platform at one point: the platform turns freely about it.
TEST(Planar3Rpr, LegsMeetingThePlatformAtOnePointAreArchitecturallySingular) {
  DesignInput in = merletInput();
  in.points["platform"] = {Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(1, 1, 0)};
  in.numbers["characteristic_length"] = 2;
  EXPECT_TRUE(findMechanismFamily("planar-3rpr")->make(in)->architecturalSingularity());
  EXPECT_FALSE(findMechanismFamily("planar-3rpr")->make(merletInput())->architecturalSingularity());
}

TEST(MechanismFamilies, BadDesignsNameTheirKey) {
  DesignInput five = generalHexapodInput();
  five.points["base"].pop_back();
  try {
    findMechanismFamily("gough-stewart")->make(five);
    FAIL() << "five base points accepted";
  } catch (const DesignError& e) {
    EXPECT_EQ(e.key(), "base");
    EXPECT_STREQ(e.what(), "`base` has 6 points of 3 coordinates (mm)");
  }
  DesignInput noPlatform = merletInput();
  noPlatform.points.erase("platform");
  EXPECT_THROW(findMechanismFamily("planar-3rpr")->make(noPlatform), DesignError);
  DesignInput zeroLength = merletInput();
  zeroLength.numbers["characteristic_length"] = 0;
  EXPECT_THROW(findMechanismFamily("planar-3rpr")->make(zeroLength), DesignError);
}

}  // namespace
}  // namespace loci
