/// @file refine.cpp
#include "fields/refine.hpp"

#include <cmath>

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

}  // namespace loci
