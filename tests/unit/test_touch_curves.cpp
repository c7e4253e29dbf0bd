/// @file test_touch_curves.cpp
/// @brief Zeros without a sign change over a volume (fields/touch_curves.hpp): the Agile Eye's
/// six singular curves in a volume of ZYX angles, against the closed form and against the curves
/// computed here from the geometry alone (the rotations that put a platform axis v_i along its
/// base axis ±u_i).
#include "fields/touch_curves.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "fields/sampling.hpp"
#include "kinematics/families/spherical_3rrr.hpp"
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

}  // namespace
}  // namespace loci
