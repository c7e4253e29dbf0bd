/// @file refine.cpp
#include "fields/refine.hpp"

#include <cmath>

#include "kinematics/singularity.hpp"

namespace loci {

double refineOntoLevel(const LevelCurve& curve, Vec2& uv, double tolerance, double maxStep,
                       int maxIterations, int heldAxis) {
  double r = curve.residual(uv);
  const double h = 1e-5 * maxStep;  // degrees; small against the curvature, large against ε
  for (int k = 0; k < maxIterations && std::abs(r) > tolerance; ++k) {
    const Vec2 gradient(
        heldAxis == 0
            ? 0.0
            : (curve.residual(uv + Vec2(h, 0)) - curve.residual(uv - Vec2(h, 0))) / (2 * h),
        heldAxis == 1
            ? 0.0
            : (curve.residual(uv + Vec2(0, h)) - curve.residual(uv - Vec2(0, h))) / (2 * h));
    const double g2 = gradient.squaredNorm();
    if (!(g2 > 0)) break;
    Vec2 step = -r * gradient / g2;
    if (step.norm() > maxStep) step *= maxStep / step.norm();
    const Vec2 next = uv + step;
    const double rNext = curve.residual(next);
    if (!(std::abs(rNext) < std::abs(r))) break;  // no progress: keep the best point
    uv = next;
    r = rNext;
  }
  return std::abs(r);
}

namespace {

RefinedVertex detDOmegaAt(const Manipulator& m, const Parametrisation& c, double level,
                          const Vec3& qDeg) {
  const Orientation o = orientation(c, radians(qDeg));
  const DetDOmegaAndGradient d = detDOmegaAndGradient(m, o);
  return {d.value - level, d.gradient * radians(1.0), o.rotation};
}

/// What of a gradient the constraint lets a step follow.
Vec3 freePart(Vec3 g, const Vec3& q, const SurfaceConstraint& constraint) {
  for (int a = 0; a < 3; ++a)
    if (constraint.held[a]) g[a] = 0;
  if (constraint.sphereRadiusDeg > 0) {
    const Vec3 n = q.normalized();
    g -= g.dot(n) * n;
  }
  return g;
}

}  // namespace

RefinedVertex refineOntoSurface(const Manipulator& m, const Parametrisation& c, double level,
                                Vec3& qDeg, const SurfaceConstraint& constraint, double tolerance,
                                double maxStep, int maxIterations) {
  if (constraint.sphereRadiusDeg > 0) qDeg *= constraint.sphereRadiusDeg / qDeg.norm();
  RefinedVertex at = detDOmegaAt(m, c, level, qDeg);
  for (int k = 0; k < maxIterations && std::abs(at.residual) > tolerance; ++k) {
    const Vec3 g = freePart(at.gradient, qDeg, constraint);
    const double g2 = g.squaredNorm();
    if (!(g2 > 0)) break;
    Vec3 step = -at.residual * g / g2;
    if (step.norm() > maxStep) step *= maxStep / step.norm();
    // The Newton step, halved while it makes no progress (far from a simple zero).
    bool progress = false;
    for (int halving = 0; halving < 10 && !progress; ++halving, step *= 0.5) {
      Vec3 next = qDeg + step;
      if (constraint.sphereRadiusDeg > 0) next *= constraint.sphereRadiusDeg / next.norm();
      const RefinedVertex there = detDOmegaAt(m, c, level, next);
      if (std::abs(there.residual) < std::abs(at.residual)) {
        qDeg = next;
        at = there;
        progress = true;
      }
    }
    if (!progress) break;  // keep the best point found
  }
  return at;
}

}  // namespace loci
