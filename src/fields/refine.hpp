/// @file refine.hpp
/// @brief Moving a point of a sampled level set onto the exact level set of the analytic field: a
/// contour's vertices onto their curve, a surface's onto det D_ω = level.
#pragma once

#include <Eigen/Core>
#include <array>

#include "fields/field.hpp"
#include "fields/plane.hpp"
#include "fields/volume.hpp"

namespace loci {

using Vec2 = Eigen::Vector2d;

/// The level set {(u, v) : f(u, v) = level} of one field on one plane.
struct LevelCurve {
  const Mechanism& mechanism;
  const Parametrisation& convention;
  const Plane& plane;
  Field field;
  double level;

  double residual(const Vec2& uv) const {
    const std::array<double, kMaxDof> q = plane.coordinates(uv[0], uv[1]);
    return evaluateField(field, mechanism, convention,
                         std::span<const double>(q.data(), plane.coordinateCount)) -
           level;
  }
};

/// Newton steps along the gradient within the plane, x ← x − r ∇r / |∇r|² with a central-
/// difference gradient (the residual itself is always the analytic field), each step at most
/// `maxStep` degrees, until |r| ≤ tolerance. With `heldAxis` 0 or 1, u or v is held fixed and
/// the steps run along the other alone (a vertex on the plane's boundary stays on it). Returns
/// the final |r|; `uv` is left at the best point found.
double refineOntoLevel(const LevelCurve& curve, Vec2& uv, double tolerance, double maxStep,
                       int maxIterations = 12, int heldAxis = -1);

/// The same along the circle |(u, v)| = radius (the edge of the disc in which a plane meets the
/// rotation vector's ball): Newton steps in the circle's angle, each at most `maxStep` degrees
/// of arc, the point kept on the circle. Returns the final |r|.
double refineOntoCircle(const LevelCurve& curve, Vec2& uv, double radius, double tolerance,
                        double maxStep, int maxIterations = 12);

/// Where a vertex of a level surface stays while it is refined: on the faces of the domain's box
/// it lies on (those coordinates held), and on the sphere |q| = sphereRadiusDeg (the boundary of
/// the rotation vector's ball) when that is > 0.
struct SurfaceConstraint {
  std::array<bool, 3> held{};
  double sphereRadiusDeg = 0;
};

/// A vertex refined onto det D_ω = level, the surface's value and gradient there.
struct RefinedVertex {
  double residual;  ///< det D_ω − level at the final point (the design's unit, mm⁶ for the paper's)
  Vec3 gradient;  ///< ∂ det D_ω / ∂q per unit of q (the paper's family: analytic, per degree)
  Mat3 rotation;  ///< R at the final point
};

/// Newton steps q ← q − r g / |g|² on r = det D_ω − level with its analytic gradient g
/// (kinematics/singularity.hpp), g projected onto what `constraint` leaves free (orthogonal to
/// the held axes and the sphere's normal; the point put back on the sphere after each step by
/// its coordinates that are not held), each step at most `maxStep` degrees and halved while it
/// does not lower |r|, until |r| ≤ tolerance. `qDeg` is left at the best point found.
RefinedVertex refineOntoSurface(const Manipulator& m, const Parametrisation& c, double level,
                                Vec3& qDeg, const SurfaceConstraint& constraint, double tolerance,
                                double maxStep, int maxIterations = 20);

/// The same for a design of any family, q the volume's free coordinates (mm, degrees): the
/// paper's family as above; the others with det D_ω's gradient in q by central differences
/// (`gradient` per unit of each coordinate) and the rotation of the pose reached. With `field`,
/// onto that field's level surface instead (its gradient by central differences for every
/// family): `reach`, the boundary of a working mode's workspace.
RefinedVertex refineOntoSurface(const Mechanism& m, const Parametrisation& c, const Volume& volume,
                                double level, Vec3& q, const SurfaceConstraint& constraint,
                                double tolerance, double maxStep, int maxIterations = 20,
                                Field field = Field::DetDOmega);

}  // namespace loci
