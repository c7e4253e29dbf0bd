/// @file refine.cpp
#include "fields/refine.hpp"

#include "kinematics/families/spherical_3ups.hpp"

#include <algorithm>
#include <array>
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

double refineOntoCircle(const LevelCurve& curve, Vec2& uv, double radius, double tolerance,
                        double maxStep, int maxIterations) {
  const auto on = [&](double angle) {
    return Vec2(radius * std::cos(angle), radius * std::sin(angle));
  };
  double angle = std::atan2(uv[1], uv[0]);
  uv = on(angle);
  double r = curve.residual(uv);
  const double maxTurn = maxStep / radius;  // radians of arc
  const double h = 1e-5 * maxTurn;
  for (int k = 0; k < maxIterations && std::abs(r) > tolerance; ++k) {
    const double slope = (curve.residual(on(angle + h)) - curve.residual(on(angle - h))) / (2 * h);
    if (!(std::abs(slope) > 0)) break;
    const double turn = std::clamp(-r / slope, -maxTurn, maxTurn);
    const double rNext = curve.residual(on(angle + turn));
    if (!(std::abs(rNext) < std::abs(r))) break;  // no progress: keep the best point
    angle += turn;
    uv = on(angle);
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

/// What of a gradient the constraint lets a step follow: its part orthogonal to every held
/// axis and to the sphere's normal (Gram–Schmidt over the constraints' normals).
Vec3 freePart(Vec3 g, const Vec3& q, const SurfaceConstraint& constraint) {
  std::array<Vec3, 4> normals;
  int count = 0;
  for (int a = 0; a < 3; ++a)
    if (constraint.held[a]) normals[count++] = Vec3::Unit(a);
  if (constraint.sphereRadiusDeg > 0) {
    Vec3 n = q.normalized();
    for (int k = 0; k < count; ++k) n -= n.dot(normals[k]) * normals[k];
    if (n.norm() > 1e-12) normals[count++] = n.normalized();
  }
  for (int k = 0; k < count; ++k) g -= g.dot(normals[k]) * normals[k];
  return g;
}

/// Puts q back on the sphere, moving only its coordinates that are not held.
void ontoSphere(Vec3& q, const SurfaceConstraint& constraint) {
  const double r = constraint.sphereRadiusDeg;
  if (!(r > 0)) return;
  double heldSquares = 0, freeSquares = 0;
  for (int a = 0; a < 3; ++a) (constraint.held[a] ? heldSquares : freeSquares) += q[a] * q[a];
  if (!(freeSquares > 0)) return;  // nothing left free to move
  const double scale = std::sqrt(std::max(0.0, r * r - heldSquares) / freeSquares);
  for (int a = 0; a < 3; ++a)
    if (!constraint.held[a]) q[a] *= scale;
}

}  // namespace

namespace {

/// The Newton iteration of refineOntoSurface, with `valueAt(q)` the residual, gradient and
/// rotation at q.
template <typename ValueAt>
RefinedVertex newtonOntoSurface(ValueAt valueAt, Vec3& qDeg, const SurfaceConstraint& constraint,
                                double tolerance, double maxStep, int maxIterations) {
  ontoSphere(qDeg, constraint);
  RefinedVertex at = valueAt(qDeg);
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
      ontoSphere(next, constraint);
      const RefinedVertex there = valueAt(next);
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

}  // namespace

RefinedVertex refineOntoSurface(const Manipulator& m, const Parametrisation& c, double level,
                                Vec3& qDeg, const SurfaceConstraint& constraint, double tolerance,
                                double maxStep, int maxIterations) {
  return newtonOntoSurface([&](const Vec3& q) { return detDOmegaAt(m, c, level, q); }, qDeg,
                           constraint, tolerance, maxStep, maxIterations);
}

RefinedVertex refineOntoSurface(const Mechanism& m, const Parametrisation& c, const Volume& volume,
                                double level, Vec3& q, const SurfaceConstraint& constraint,
                                double tolerance, double maxStep, int maxIterations, Field field) {
  const Manipulator* paper = paperDesignOf(m);
  if (paper && volume.axes == std::array{0, 1, 2} && field == Field::DetDOmega)
    return refineOntoSurface(*paper, c, level, q, constraint, tolerance, maxStep, maxIterations);
  // Newton in the grid's cells, s_a = q_a / spacing_a, so that a step of mm and degrees is one
  // of cells in each (maxStep, in the largest spacing, is then a cell).
  const int n = volume.coordinateCount;
  const Vec3 spacing(volume.spacing(0), volume.spacing(1), volume.spacing(2));
  const double largest = spacing.maxCoeff();
  const auto fieldAt = [&](const Vec3& cells) {
    const std::array<double, kMaxDof> all = volume.coordinates(cells.cwiseProduct(spacing));
    return evaluateField(field, m, c, std::span<const double>(all.data(), n));
  };
  const auto valueAt = [&](const Vec3& cells) {
    RefinedVertex v;
    v.residual = fieldAt(cells) - level;
    // Central differences a hundred-thousandth of a cell apart (the residual itself is the
    // field's exact value; the gradient only steers Newton's steps).
    // At the boundary of a working mode's reach, one side may be out of it (not a number):
    // the difference on the other side then.
    const double here = v.residual + level;
    for (int a = 0; a < 3; ++a) {
      Vec3 plus = cells, minus = cells;
      plus[a] += 1e-5;
      minus[a] -= 1e-5;
      const double up = fieldAt(plus), down = fieldAt(minus);
      v.gradient[a] = std::isfinite(up) && std::isfinite(down) ? (up - down) / 2e-5
                      : std::isfinite(up)                      ? (up - here) / 1e-5
                                                               : (here - down) / 1e-5;
    }
    const std::array<double, kMaxDof> all = volume.coordinates(cells.cwiseProduct(spacing));
    v.rotation = m.poseOf(c, PoseVector::Map(all.data(), n)).pose.rotation;
    return v;
  };
  Vec3 cells = q.cwiseQuotient(spacing);
  RefinedVertex reached =
      newtonOntoSurface(valueAt, cells, constraint, tolerance, maxStep / largest, maxIterations);
  q = cells.cwiseProduct(spacing);
  reached.gradient = reached.gradient.cwiseQuotient(spacing);  // per unit of each coordinate
  return reached;
}

}  // namespace loci
