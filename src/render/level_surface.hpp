/// @file level_surface.hpp
/// @brief The level surface det D_ω = level of a sampled volume: marching cubes on the grid
/// (vtkFlyingEdges3D), cut to the domain (the rotation vector's ball), then every vertex moved
/// onto the exact surface of the analytic field.
#pragma once

#include <vtkSmartPointer.h>

#include "fields/sampling.hpp"
#include "fields/touch_curves.hpp"

class vtkDataArray;
class vtkPolyData;

namespace loci {

/// What the refinement reached, over every vertex.
struct LevelSurfaceReport {
  double tolerance =
      0;  ///< asked: |det D_ω − level| ≤ this, 1e-10 of maxAbs (1e-12 for other families)
  double maxAbs = 0;         ///< the largest |det D_ω| over the volume's samples (its unit)
  double worstResidual = 0;  ///< reached: the largest |det D_ω − level| (its unit)
  int unconverged = 0;       ///< vertices above the tolerance
  /// Vertices where the surface meets the boundary of a working mode's reach: on it (a billionth
  /// of a cell inside), moved along it onto the surface where Newton in its tangent plane gets
  /// there within a cell; the largest |value − level| there.
  int onReachBoundary = 0;
  int settledOnBoundary = 0;  ///< of them, moved along it onto the surface (to the tolerance)
  double worstOnBoundary = 0;
  /// Vertices of det D_ω's surface on that boundary or within a cell of it that did not reach
  /// the surface, left out with their triangles (their points stay, in no cell).
  int leftOut = 0;
};

/// The surface det D_ω = level over the volume, as triangles whose points are the coordinates
/// (q1, q2, q3) in degrees (double precision), each vertex refined to |det D_ω − level| ≤
/// 1e-10 · max |det D_ω| (1e-12 for the other families) over the volume's samples. A vertex on a
/// face of the volume's box stays on it, one on the ball's sphere stays on the sphere, so the
/// surface ends exactly on the domain's boundary. Each triangle turns its front (counter-clockwise)
/// side towards det D_ω > level.
///
/// Point arrays: `det_D_omega` (the value at the vertex, mm⁶), `gradient` (∂ det D_ω / ∂q, mm⁶
/// per degree, analytic; the other families' per unit of each coordinate, by central
/// differences), `quaternion` (w, x, y, z with w ≥ 0: the vertex's rotation) and `lengths`
/// (L1 … Ln in mm, by inverse position). Cell arrays `field` (det D_ω's index in
/// kAllFields) and `level`, as for level curves.
///
/// `sampled` must hold det D_ω.
///
/// A design with working modes: the surface ends where the working mode's reach does (cut there
/// as the ball's sphere cuts it), and every vertex has the point array `reach` too. With `field`
/// = Field::Reach, the boundary of that reach itself (where a leg is stretched out or folded:
/// type I), its vertices refined onto reach = 0 and `det_D_omega` det D_ω's value there.
vtkSmartPointer<vtkPolyData> levelSurface(const SampledVolume& sampled, const Mechanism& m,
                                          const Parametrisation& c, double level,
                                          LevelSurfaceReport* report = nullptr,
                                          Field field = Field::DetDOmega);

/// Where `field` touches zero without a sign change in the volume (fields/touch_curves.hpp), with
/// the point arrays of levelSurface's surfaces (`gradient` zero: at such a zero the field has
/// none, or none that is not zero) and its cell arrays: a polyline per curve, a vertex per point
/// alone, `level` 0, `field` the field searched.
vtkSmartPointer<vtkPolyData> touchCurvesData(const TouchCurves& touches, Field field,
                                             const Volume& volume, const Mechanism& m,
                                             const Parametrisation& c);

/// Turns each triangle of `surface` (its vertex order) so that its front, the counter-clockwise
/// side, faces the sum of the 3-vectors `towards` at its vertices. The surface's points and
/// `towards` must be doubles, as levelSurface makes them.
void turnTriangles(vtkPolyData* surface, vtkDataArray* towards);

}  // namespace loci
