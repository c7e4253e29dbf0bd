/// @file contours.hpp
/// @brief Level curves of a sampled field: marching squares on the grid (vtkContourFilter),
/// then every vertex moved onto the exact curve of the analytic field.
#pragma once

#include <vtkSmartPointer.h>

#include <algorithm>
#include <vector>

#include "fields/field.hpp"
#include "fields/refine.hpp"
#include "fields/sampling.hpp"

class vtkImageData;
class vtkPolyData;

namespace loci {

/// The sampled fields as a vtkImageData over (u, v) in degrees, one named point array per
/// field, named as in the field table. The arrays read the sampled values in place: `sampled`
/// must outlive the image (a Figure holds both).
vtkSmartPointer<vtkImageData> toImageData(const SampledPlane& sampled);
vtkSmartPointer<vtkImageData> toImageData(SampledPlane&&) = delete;  // it would outlive them

/// The fields a volume was sampled for, over (q1, q2, q3) in degrees, read in place as for
/// planes; for the rotation vector's ball, with VTK's ghost array (`vtkGhostType`) marking the
/// samples outside the ball hidden.
vtkSmartPointer<vtkImageData> toImageData(const SampledVolume& sampled);
vtkSmartPointer<vtkImageData> toImageData(SampledVolume&&) = delete;

/// The curves f = level for each level, as polylines of points (u, v, 0) in degrees (double
/// precision), each vertex refined onto the analytic curve.
///
/// The zero set of det D is the union of the zero sets of its factors det D_ω (the
/// manipulator's singularities) and det E (the angles'), so det D = 0 is drawn as the two:
/// each is a smooth curve family on its own, exact and continuous where the two cross, where a
/// contour of the product would be ambiguous.
///
/// Cell arrays: `field` (index in kAllFields of the field asked for), `level`, and
/// `representation` (1 for curves where only the angles are singular, det E = 0). Point arrays
/// L1, L2, L3: the actuator lengths at each vertex by inverse position (the curve in joint
/// space).
vtkSmartPointer<vtkPolyData> levelCurves(const SampledPlane& sampled, vtkImageData* image,
                                         const Mechanism& m, const Parametrisation& c, Field field,
                                         const std::vector<double>& levels);

/// `representation` of the vertices (vtkVertex cells) where a field is zero without changing
/// sign (fields/touch_zeros.hpp); curves' are 0 (the manipulator's) or 1 (the parametrisation's).
inline constexpr int kTouchRepresentation = 2;

/// The points where `field` is zero without changing sign, as one vertex cell each, and the
/// chains of them along which it is (a polyline each), with the curves' arrays (`field`,
/// `level` 0, `representation` kTouchRepresentation; L1 … Ln at each point). A figure's curves
/// hold the vertices first (vtkPolyData's cells: vertices, then lines).
vtkSmartPointer<vtkPolyData> touchPoints(const SampledPlane& sampled, const Mechanism& m,
                                         const Parametrisation& c, Field field,
                                         const std::vector<Vec2>& points,
                                         const std::vector<std::vector<Vec2>>& curves);

}  // namespace loci
