/// @file test_refine.cpp
/// @brief Newton refinement onto a level curve, against bisection along a line.
#include <gtest/gtest.h>

#include <cmath>

#include "fields/refine.hpp"
#include "kinematics/families/spherical_3ups.hpp"

namespace loci {
namespace {

Plane fig02Plane() {
  Plane p;
  p.fix(0, 60);
  return p;
}

/// A zero of the curve's residual on the segment a–b, by bisection.
Vec2 bisect(const LevelCurve& curve, Vec2 a, Vec2 b) {
  double fa = curve.residual(a);
  for (int k = 0; k < 200; ++k) {
    const Vec2 mid = 0.5 * (a + b);
    const double fm = curve.residual(mid);
    if ((fm < 0) == (fa < 0)) {
      a = mid;
      fa = fm;
    } else {
      b = mid;
    }
  }
  return 0.5 * (a + b);
}

TEST(Refine, ReachesTheToleranceOnADeterminantCurve) {
  const Manipulator m = paperManipulator();
  const Plane plane = fig02Plane();
  const std::unique_ptr<Mechanism> design = makeSpherical3Ups(m);
  const LevelCurve curve{*design, defaultParametrisation(), plane, Field::DetDOmega, 0.0};
  // Walk along v at u = 200; wherever the residual changes sign within a 1° cell, start from
  // the cell's linear interpolation and refine.
  int found = 0;
  for (double v = 0; v < 360; v += 1) {
    const Vec2 a(200, v), b(200, v + 1);
    const double fa = curve.residual(a), fb = curve.residual(b);
    if ((fa < 0) == (fb < 0)) continue;
    Vec2 uv = a + (b - a) * (fa / (fa - fb));
    const double r = refineOntoLevel(curve, uv, 1e-12 * 4e16, 1.0);
    EXPECT_LE(r, 1e-12 * 4e16);
    // Newton may move along the curve, but stays on it: the bisection root of the residual
    // along the gradient line through uv is uv itself.
    EXPECT_LE(std::abs(curve.residual(uv)), 1e-12 * 4e16);
    EXPECT_LT((uv - bisect(curve, a, b)).norm(), 1.0);
    ++found;
  }
  EXPECT_GE(found, 2);
}

TEST(Refine, ReachesTheToleranceOnALengthCurve) {
  const Manipulator m = paperManipulator();
  Plane plane;
  plane.fix(0, 30);
  const std::unique_ptr<Mechanism> design = makeSpherical3Ups(m);
  const LevelCurve curve{*design, defaultParametrisation(), plane, Field::L1, 400.1622};
  // (130, 230) is on the curve to the 4 decimals of the level: start 0.7° away.
  Vec2 uv(130.5, 230.5);
  const double r = refineOntoLevel(curve, uv, 1e-9, 1.0);
  EXPECT_LE(r, 1e-9);
  EXPECT_LT((uv - Vec2(130, 230)).norm(), 1.0);
}

TEST(Refine, StepsAreBoundedAndTheBestPointIsKept) {
  const Manipulator m = paperManipulator();
  const Plane plane = fig02Plane();
  const std::unique_ptr<Mechanism> design = makeSpherical3Ups(m);
  const LevelCurve curve{*design, defaultParametrisation(), plane, Field::L2,
                         1e6};  // unreachable level
  Vec2 uv(100, 100);
  const double before = std::abs(curve.residual(uv));
  const double after = refineOntoLevel(curve, uv, 1e-9, 1.0, 5);
  EXPECT_LE(after, before);
  EXPECT_LE((uv - Vec2(100, 100)).norm(), 5.0 + 1e-12);
}

}  // namespace
}  // namespace loci
