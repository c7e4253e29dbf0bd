/// @file test_touch_curves.cpp
/// @brief Zeros without a sign change over a volume (fields/touch_curves.hpp): the Agile Eye's
/// six singular curves in a volume of ZYX angles, against the closed form and against the curves
/// computed here from the geometry alone (the rotations that put a platform axis v_i along its
/// base axis ±u_i).
#include "fields/touch_curves.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "family_designs.hpp"
#include "fields/sampling.hpp"
#include "fields/simplex.hpp"
#include "fields/touch_certificate.hpp"
#include "kinematics/families/gough_stewart.hpp"
#include "kinematics/families/spherical_3rrr.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/manipulator.hpp"
#include "kinematics/parametrisation.hpp"

namespace loci {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

/// `x` to three significant digits, for a test's recorded properties.
std::string shortText(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

double closedForm(const Mat3& r) {
  return r(0, 0) * r(1, 1) * r(2, 2) + r(0, 2) * r(1, 0) * r(2, 1);
}

/// The angle (radians) between two rotations, from ‖A − B‖_F = 2√2 sin(angle / 2).
double angleBetween(const Mat3& a, const Mat3& b) {
  return 2 * std::asin(std::min(1.0, (a - b).norm() / (2 * std::sqrt(2.0))));
}

/// How far (radians of turn) rotation r is from the found curves: from the rotation at the point
/// of the nearest piece (in coordinates) to r's coordinates, over the pieces within 2° of them.
double distanceToCurves(const Mat3& r, const Parametrisation& c, const TouchCurves& found) {
  const Vec3 q = c.coordinatesInRangeDeg(r);
  double best = 1e300;
  for (const std::vector<Vec3>& curve : found.curves)
    for (std::size_t k = 0; k + 1 < curve.size(); ++k) {
      const Vec3 ab = curve[k + 1] - curve[k];
      const double t = std::clamp((q - curve[k]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const Vec3 nearest = curve[k] + t * ab;
      if ((nearest - q).norm() > 2) continue;
      best = std::min(best, angleBetween(r, c.orientation(nearest * kDeg).rotation));
    }
  return best;
}

struct Found {
  TouchCurves curves;
  TouchCurveReport report;
};

Found agileEyeCurves(const Parametrisation& c, const Volume& v) {
  const auto m = makeSpherical3Rrr(agileEyeDesign());
  const std::vector<Field> fields{Field::DetDOmega, Field::DetC};
  const SampledVolume sampled = sampleVolume(*m, c, v, fields);
  Found f;
  f.curves = touchCurves(sampled, Field::DetDOmega, *m, c, 1e-5, &f.report);
  return f;
}

/// Checks the curves found in `c`'s volume `v`: every vertex singular by the closed form to 1e-9;
/// every rotation of the six curves R v0_i = ±u_i computed here (R0 turning v0_i onto ±u_i, then
/// any turn about v0_i before it), every half degree of the turn, within 1e-6 rad of a found
/// curve (both volumes hold every rotation); `pieces` curves in the coordinates.
void expectTheSixCurves(const Parametrisation& c, const Found& found, int pieces) {
  const Spherical3RrrDesign design = agileEyeDesign();
  for (const auto& curve : found.curves.curves)
    for (const Vec3& q : curve)
      ASSERT_LE(std::abs(closedForm(c.orientation(q * kDeg).rotation)), 1e-9)
          << c.name << " at " << q.transpose();
  for (const Vec3& q : found.curves.points)
    ASSERT_LE(std::abs(closedForm(c.orientation(q * kDeg).rotation)), 1e-9)
        << c.name << " at " << q.transpose();
  EXPECT_EQ(found.curves.curves.size(), static_cast<std::size_t>(pieces)) << c.name;
  double worst = 0;
  for (int leg = 0; leg < 3; ++leg)
    for (const double sign : {1.0, -1.0}) {
      const Mat3 r0 = Eigen::Quaterniond::FromTwoVectors(design.v0[leg], sign * design.u[leg])
                          .toRotationMatrix();
      for (double turn = 0; turn < 360; turn += 0.5) {
        const Mat3 r = r0 * Eigen::AngleAxisd(turn * kDeg, design.v0[leg]).toRotationMatrix();
        ASSERT_LE(std::abs(closedForm(r)), 1e-12);
        const double distance = distanceToCurves(r, c, found.curves);
        worst = std::max(worst, distance);
        EXPECT_LE(distance, 1e-6) << c.name << ": leg " << leg + 1 << (sign > 0 ? " +u" : " −u")
                                  << ", missed " << c.coordinatesInRangeDeg(r).transpose();
      }
    }
  ::testing::Test::RecordProperty(std::string(c.name) + "_worst_rad", shortText(worst));
}

// The Agile Eye over tilt and torsion (φ, σ in [−180°, 180°], θ in [0°, 180°]), every orientation
// once: det D_ω touches zero on the six curves where a leg's axes are in line and never changes
// sign. Seventeen pieces in these coordinates: a curve through θ = 0 (where the azimuth is free)
// is a line across φ there, and the faces φ, σ = ±180° cut others in two.
TEST(TouchCurves, TheAgileEyesSixSingularCurvesOverTiltAndTorsion) {
  const Parametrisation& c = *findParametrisation("tilt-torsion");
  Volume v;
  v.ranges = {{{-180, 180}, {0, 180}, {-180, 180}}};
  v.step = {4, 4, 4};
  const Found found = agileEyeCurves(c, v);
  expectTheSixCurves(c, found, 17);
}

// The same in the rotation vector's ball |r| ≤ 180°: six arcs, each from a half-turn on the
// sphere to its opposite (the same rotation), ending on the sphere.
TEST(TouchCurves, TheAgileEyesSixSingularCurvesInTheRotationVectorsBall) {
  const Parametrisation& c = *findParametrisation("rotvec");
  Volume v;
  v.ranges = {{{-180, 180}, {-180, 180}, {-180, 180}}};
  v.step = {5, 5, 5};
  v.ballRadiusDeg = 180;
  const Found found = agileEyeCurves(c, v);
  expectTheSixCurves(c, found, 6);
  for (const auto& curve : found.curves.curves) {
    EXPECT_NEAR(curve.front().norm(), 180, 1e-9);
    EXPECT_NEAR(curve.back().norm(), 180, 1e-9);
    EXPECT_LE((curve.front() + curve.back()).norm(), 1e-6) << "not opposite";
  }
}

// The reach (min_i Δ_i, Δ_i = |u_i × v_i|²) has double zeros on the same six curves, where the
// simplex alone (|f| ≤ 1e-9 max |f|) places a vertex only to √1e-9 rad: Newton's method on ∇f = 0
// places every vertex on them, a platform axis R v0_i along its base axis ±u_i, to 1e-9 rad.
TEST(TouchCurves, TheReachsDoubleZerosArePlacedOnTheCurves) {
  const Parametrisation& c = *findParametrisation("tilt-torsion");
  Volume v;
  v.ranges = {{{-180, 180}, {0, 180}, {-180, 180}}};
  v.step = {4, 4, 4};
  const auto m = makeSpherical3Rrr(agileEyeDesign());
  const std::vector<Field> fields{Field::Reach, Field::DetC};
  const SampledVolume sampled = sampleVolume(*m, c, v, fields);
  const TouchCurves found = touchCurves(sampled, Field::Reach, *m, c);
  const Spherical3RrrDesign design = agileEyeDesign();
  std::size_t vertices = 0;
  double worst = 0;
  for (const auto& curve : found.curves)
    for (const Vec3& q : curve) {
      const Mat3 r = c.orientation(q * kDeg).rotation;
      double off = 1e300;  // the sine of the angle from the nearest leg's ±u_i
      for (int leg = 0; leg < 3; ++leg)
        off = std::min(off, (r * design.v0[leg]).cross(design.u[leg]).norm());
      worst = std::max(worst, off);
      ++vertices;
    }
  EXPECT_GE(found.curves.size(), 6u);
  EXPECT_GE(vertices, 100u);
  EXPECT_LE(worst, 1e-9);
  ::testing::Test::RecordProperty("worst_rad", shortText(worst));
}

/// The longest of `found`'s curves (by its chord and its vertices).
std::vector<std::vector<Vec3>>::iterator longestCurve(TouchCurves& found) {
  return std::max_element(
      found.curves.begin(), found.curves.end(), [](const auto& a, const auto& b) {
        return (a.front() - a.back()).norm() + a.size() < (b.front() - b.back()).norm() + b.size();
      });
}

// Where det D_ω is a series of the volume's coordinates, the volume is certified: the paper's
// design over XYZ angles (its sets of undecided boxes each a zero where det D_ω changes sign about
// it, where sheets of the surface meet: none touches zero), the hexapod over tilt and torsion at a
// fixed position (every set again on a surface drawn), and the 3-RPR over (x, y, φ). Over the
// rotation vector, and for a general 3-RRR's det D_ω (whose rows hold its legs' inverse
// kinematics: in a volume loci does not bound it by their square roots), there are no such
// bounds.
TEST(TouchCurves, VolumesWhereDetDOmegaIsASeriesAreCertified) {
  const auto paper = makeSpherical3Ups(paperManipulator());
  Volume xyz;
  xyz.step = {6, 6, 6};
  const Parametrisation& xyzAngles = *findParametrisation("xyz");
  SampledVolume sampled = sampleVolume(*paper, xyzAngles, xyz, std::vector{Field::DetDOmega});
  TouchCurves found = touchCurves(sampled, Field::DetDOmega, *paper, xyzAngles);
  EXPECT_TRUE(found.curves.empty());
  EXPECT_TRUE(found.points.empty());
  TouchCurveCertificate c = certifyTouchCurves(sampled, Field::DetDOmega, *paper, xyzAngles, found);
  EXPECT_TRUE(c.certified());
  EXPECT_GT(c.sets, 0);
  EXPECT_GE(c.onDrawnSurfaces, c.sets);  // each set at least one
  EXPECT_EQ(c.foundBySets, 0);
  EXPECT_TRUE(found.points.empty());
  EXPECT_LE(c.finest.maxCoeff(), 360 * 1e-3);
  // Over tilt and torsion (volume-tilt-torsion's ranges), where a set runs along the chart's
  // degenerate face θ = 180°: its searches from the set's size slide along the surface to zeros
  // beside the boxes left, and from a box's own size find those among them.
  const Parametrisation& tiltTorsion = *findParametrisation("tilt-torsion");
  Volume tilted;
  tilted.ranges = {{{-180, 180}, {0, 180}, {-180, 180}}};
  tilted.step = {6, 6, 6};
  sampled = sampleVolume(*paper, tiltTorsion, tilted, std::vector{Field::DetDOmega});
  found = touchCurves(sampled, Field::DetDOmega, *paper, tiltTorsion);
  c = certifyTouchCurves(sampled, Field::DetDOmega, *paper, tiltTorsion, found);
  EXPECT_TRUE(c.certified()) << c.unexplained << " " << c.firstUnexplained.transpose();
  EXPECT_GE(c.onDrawnSurfaces, c.sets);
  EXPECT_TRUE(found.points.empty());

  const auto hexapod = test::generalHexapod();
  const Parametrisation& tilt = *findParametrisation("tilt-torsion");
  Volume orientations;
  orientations.coordinateCount = 6;
  orientations.axes = {3, 4, 5};
  orientations.at = {10, -20, 350, 0, 0, 0};
  orientations.ranges = {{{-180, 180}, {0, 180}, {-180, 180}}};
  orientations.step = {12, 6, 12};
  sampled = sampleVolume(*hexapod, tilt, orientations, std::vector{Field::DetDOmega});
  found = touchCurves(sampled, Field::DetDOmega, *hexapod, tilt);
  c = certifyTouchCurves(sampled, Field::DetDOmega, *hexapod, tilt, found);
  EXPECT_TRUE(c.certified());
  EXPECT_GE(c.onDrawnSurfaces, c.sets);  // each set at least one
  EXPECT_TRUE(found.points.empty());

  const auto planar = test::merlet();
  Volume plane;
  plane.coordinateCount = 3;
  plane.ranges = {{{-5, 15}, {-5, 15}, {-180, 180}}};
  plane.step = {0.5, 0.5, 8};
  sampled = sampleVolume(*planar, xyzAngles, plane, std::vector{Field::DetDOmega});
  found = touchCurves(sampled, Field::DetDOmega, *planar, xyzAngles);
  c = certifyTouchCurves(sampled, Field::DetDOmega, *planar, xyzAngles, found);
  EXPECT_TRUE(c.bounded);
  EXPECT_TRUE(c.certified());

  Volume ball;
  ball.ranges = {{{-180, 180}, {-180, 180}, {-180, 180}}};
  ball.step = {10, 10, 10};
  ball.ballRadiusDeg = 180;
  EXPECT_FALSE(
      certifyVolume(ball, Field::DetDOmega, *paper, *findParametrisation("rotvec"), 1e-2).bounded);
  const auto general = makeSpherical3Rrr(symmetricDesign(50, 70, 40, 55));
  EXPECT_FALSE(certifyVolume(xyz, Field::DetDOmega, *general, xyzAngles, 1e-2).bounded);
}

// The legs' margins of reach Δ_i are quadratic in R: in a volume each is a series, and the reach
// (min_i Δ_i, whose zeros are det C's) is certified. A general 3-RRR's over XYZ angles, where
// boxes that two legs' boundaries cross are decided by a direction both margins rise along: no
// set is left. The Agile Eye's Δ_i = |u_i × v_i|² touch zero on its six curves: over ZYX angles
// the reach is certified by the curves found, and not without the longest of them.
TEST(TouchCurves, TheReachIsCertifiedInVolumesLegByLeg) {
  const Parametrisation& xyzAngles = *findParametrisation("xyz");
  const std::vector<Field> fields{Field::DetDOmega, Field::Reach, Field::DetC};
  const auto general = makeSpherical3Rrr(symmetricDesign(50, 70, 40, 55));
  Volume xyz;
  xyz.step = {6, 6, 6};
  SampledVolume sampled = sampleVolume(*general, xyzAngles, xyz, fields);
  TouchCurves found = touchCurves(sampled, Field::Reach, *general, xyzAngles);
  EXPECT_TRUE(found.curves.empty());
  TouchCurveCertificate c = certifyTouchCurves(sampled, Field::Reach, *general, xyzAngles, found);
  EXPECT_TRUE(c.certified()) << c.unexplained << " " << c.firstUnexplained.transpose();
  EXPECT_EQ(c.sets, 0);
  EXPECT_TRUE(found.points.empty());

  const auto eye = makeSpherical3Rrr(agileEyeDesign());
  const Parametrisation& zyx = *findParametrisation("zyx");
  Volume v;
  v.ranges = {{{-180, 180}, {-81, 81}, {-180, 180}}};
  v.step = {6, 6, 6};
  sampled = sampleVolume(*eye, zyx, v, fields);
  found = touchCurves(sampled, Field::Reach, *eye, zyx);
  ASSERT_GE(found.curves.size(), 4u);
  TouchCurves all = found;
  c = certifyTouchCurves(sampled, Field::Reach, *eye, zyx, all);
  EXPECT_TRUE(c.certified()) << c.unexplained << " " << c.firstUnexplained.transpose();
  EXPECT_GE(c.sets, 1);
  EXPECT_EQ(c.foundBySets, 0);
  const auto longest = longestCurve(found);
  found.curves.erase(longest);
  EXPECT_FALSE(certifyTouchCurves(sampled, Field::Reach, *eye, zyx, found).certified());
}

// The Agile Eye's legs have both arcs 90°, so that det Q = det D_ω det C is a polynomial of R
// (r11 r22 r33 + r13 r21 r32): its volume of ZYX angles with |θ2| ≤ 81° (at ±90° the angles lock
// and det D_ω is zero over the whole plane) is certified, every set of boxes left a tube about the
// curves found. Without one of the curves found, it is not: the tube about it
// is no other curve's, and no one point accounts for it: not one the search finds, nor one of
// the curve's given in its place.
TEST(TouchCurves, TheAgileEyesVolumeIsCertifiedByItsCurvesAndNotWithoutOne) {
  const auto eye = makeSpherical3Rrr(agileEyeDesign());
  const Parametrisation& zyx = *findParametrisation("zyx");
  Volume v;
  v.ranges = {{{-180, 180}, {-81, 81}, {-180, 180}}};
  v.step = {6, 6, 6};
  const SampledVolume sampled =
      sampleVolume(*eye, zyx, v, std::vector{Field::DetDOmega, Field::DetC});
  TouchCurves found = touchCurves(sampled, Field::DetDOmega, *eye, zyx);
  ASSERT_GE(found.curves.size(), 4u);
  TouchCurves all = found;
  const TouchCurveCertificate c = certifyTouchCurves(sampled, Field::DetDOmega, *eye, zyx, all);
  EXPECT_TRUE(c.certified()) << c.unexplained << " " << c.firstUnexplained.transpose();
  EXPECT_GE(c.sets, 1);
  EXPECT_EQ(c.foundBySets, 0);
  // The longest curve left out.
  const auto longest = longestCurve(found);
  const Vec3 middle = (*longest)[longest->size() / 2];
  found.curves.erase(longest);
  TouchCurves withoutIt = found;
  const TouchCurveCertificate without =
      certifyTouchCurves(sampled, Field::DetDOmega, *eye, zyx, withoutIt);
  EXPECT_FALSE(without.certified());
  EXPECT_GE(without.unexplained, 1);
  // Nor with one point of it found in its place: a point accounts for a tube no longer than
  // 40 boxes about it.
  found.points.push_back(middle);
  EXPECT_FALSE(certifyTouchCurves(sampled, Field::DetDOmega, *eye, zyx, found).certified());
}

// The converse: where det D_ω and its gradient are both zero, no volume about the point is
// certified whole. Two designs with such a point where two rows of D_ω vanish, so that det D_ω =
// O(|ω|²) there: one of the paper's family whose first two platform points are its base points
// (rows 2 A_i × R B_i, zero at R = I for i = 1, 2), and a hexapod at (0, 0, 350 mm) whose first
// two legs have no length there (rows (s_i, c_i × s_i), s_i = 0), over its ZYX angles (a series
// trimmed from degree 6 to 3 an angle). About the identity, 40 volumes of 1° to 10° a side, the
// identity anywhere in them: each has undecided boxes. (The paper's own design has no such
// point: where its volume's boxes stay undecided, sheets of det D_ω = 0 pass near each other, and
// f has a saddle of a small value.)
TEST(TouchCurves, NoVolumeAboutAZeroOfDetDOmegaAndItsGradientIsCertifiedWhole) {
  Manipulator design = paperManipulator();
  design.platform[0] = design.base[0];
  design.platform[1] = design.base[1];
  const auto paper = makeSpherical3Ups(design);
  GoughStewartDesign legs;
  legs.base = {Vec3(300, 40, 10),   Vec3(120, 280, -15), Vec3(-170, 240, 20),
               Vec3(-290, -60, -5), Vec3(-90, -300, 12), Vec3(190, -220, -18)};
  legs.platform = {Vec3(300, 40, -340), Vec3(120, 280, -365), Vec3(-110, 100, 5),
                   Vec3(-150, -30, -9), Vec3(-30, -160, 14),  Vec3(120, -90, -6)};
  legs.characteristicLength = 150;
  const auto hexapod = makeGoughStewart(legs);
  const Parametrisation& xyz = *findParametrisation("xyz");
  const Parametrisation& zyx = *findParametrisation("zyx");
  std::mt19937 random(25);
  std::uniform_real_distribution<double> fraction(0, 1);
  for (const bool six : {false, true}) {
    const Mechanism& m = six ? *hexapod : *paper;
    const Parametrisation& c = six ? zyx : xyz;
    std::array<double, kMaxDof> home{};
    if (six) home = {0, 0, 350, 0, 0, 0};
    const auto f = [&](const Vec3& q) {
      std::array<double, kMaxDof> all = home;
      for (int a = 0; a < 3; ++a) all[static_cast<std::size_t>(m.dof() - 3 + a)] = q[a];
      return evaluateField(Field::DetDOmega, m, c, std::span<const double>(all.data(), m.dof()));
    };
    // That the identity is such a point, by central differences: f and ∇f there against f's size
    // a degree away.
    double scale = 0, gradient = 0;
    for (int j = 0; j < 3; ++j) {
      const Vec3 e = Vec3::Unit(j);
      scale = std::max({scale, std::abs(f(e)), std::abs(f(-e))});
      gradient += std::abs(f(1e-4 * e) - f(-1e-4 * e)) / 2e-4;
    }
    ASSERT_GT(scale, 0);
    EXPECT_LE(std::abs(f(Vec3::Zero())), 1e-12 * scale);
    EXPECT_LE(gradient, 1e-3 * scale);
    for (int trial = 0; trial < 40; ++trial) {
      Volume v;
      v.coordinateCount = m.dof();
      v.at = home;
      for (int a = 0; a < 3; ++a) v.axes[a] = m.dof() - 3 + a;
      for (int a = 0; a < 3; ++a) {
        const double side = 1 + 9 * fraction(random), before = side * fraction(random);
        v.ranges[a] = {-before, side - before};
        v.step[a] = side / 4;
      }
      const VolumeCertificate about = certifyVolume(v, Field::DetDOmega, m, c, 1e-3);
      ASSERT_TRUE(about.bounded && about.complete) << m.family();
      EXPECT_FALSE(about.undecided.empty())
          << m.family() << " " << v.ranges[0][0] << " " << v.ranges[1][0] << " " << v.ranges[2][0];
    }
  }
}

}  // namespace
}  // namespace loci
