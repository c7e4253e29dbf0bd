/// @file refine.hpp
/// @brief Moving a point of a sampled contour onto the exact level curve of the analytic field.
#pragma once

#include <Eigen/Core>

#include "fields/field.hpp"
#include "fields/plane.hpp"

namespace loci {

using Vec2 = Eigen::Vector2d;

/// The level set {(u, v) : f(u, v) = level} of one field on one plane.
struct LevelCurve {
  const Manipulator& manipulator;
  const Parametrisation& convention;
  const Plane& plane;
  Field field;
  double level;

  double residual(const Vec2& uv) const {
    return evaluateField(field, manipulator, convention, plane.angles(uv[0], uv[1])) - level;
  }
};

/// Newton steps along the gradient within the plane, x ← x − r ∇r / |∇r|² with a central-
/// difference gradient (the residual itself is always the analytic field), each step at most
/// `maxStep` degrees, until |r| ≤ tolerance. With `heldAxis` 0 or 1, u or v is held fixed and
/// the steps run along the other alone (a vertex on the plane's boundary stays on it). Returns
/// the final |r|; `uv` is left at the best point found.
double refineOntoLevel(const LevelCurve& curve, Vec2& uv, double tolerance, double maxStep,
                       int maxIterations = 12, int heldAxis = -1);

}  // namespace loci
