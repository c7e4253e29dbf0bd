/// @file surface_mesh.hpp
/// @brief The mesh a surface panel draws: a grid chosen by the plot's size in pixels (not by the
/// plane's sampling, which the level curves keep), refined where its flat cells would stray from
/// the field, the field and its analytic gradient evaluated exactly at every vertex.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <span>
#include <string>
#include <vector>

#include "fields/field.hpp"
#include "fields/plane.hpp"
#include "fields/sampling.hpp"
#include "figure/panel_declarations.hpp"  // kMinDisplayVertices, kMaxDisplayVertices

namespace loci {

/// World coordinates of a 3D plot over a plane: the plane's (u, v) square whatever its ranges,
/// kPlotSide world units a side, so that a plot of 100° by 1440° is as legible as one of 360°
/// by 360°; and z = (value − offset) · scale.
struct SurfaceWorld {
  double u0 = 0, v0 = 0, su = 1, sv = 1;
  double offset = 0, scale = 1;  ///< z = (value − offset) · scale
  double unit = 1;               ///< tick labels show value / unit
  std::string title;             ///< of the z axis, markup
  Vec3 at(double u, double v, double value) const {
    return Vec3((u - u0) * su, (v - v0) * sv, (value - offset) * scale);
  }
};

constexpr double kPlotSide = 360;  ///< world units of the plot's square

/// The plane's square in world units, z = value (scale and offset to be set).
SurfaceWorld surfaceWorldOf(const Plane& p);

/// The display grid starts at one vertex every kPixelsPerVertex pixels of the plot's side
/// (BENCHMARKS.md, "The display mesh": the image difference against triangles drawn), and an
/// axis is refined while its cells stray more than kLargestSagPixels from the fields.
/// Refinement stops when the grid would hold more than kRefinementBudget times the vertices it
/// started with, which bounds its memory (PanelKind::estimateBytes).
constexpr double kPixelsPerVertex = 3;
constexpr double kLargestSagPixels = 0.5;
constexpr int kRefinementBudget = 4;

/// The display grid's vertices a side before any refinement, for a plot whose world units are
/// `worldPerPixel` on the screen: one every kPixelsPerVertex pixels of its side.
int startingVertices(double worldPerPixel);

/// The least and the largest value of `fields` over the scene's samples and over the plane at
/// `vertices` a side: a surface drawn finer than it is sampled shows the values between the
/// samples, and its box and colours must hold them.
std::array<double, 2> drawnRange(const SampledPlane& sampled, const Mechanism& m,
                                 const Parametrisation& c, std::span<const Field> fields,
                                 int vertices);

/// The plane's ranges split into nu × nv vertices.
Plane displayPlane(const Plane& p, int nu, int nv);

/// The grid a surface is drawn from, and how far (world units) its flat cells stray from the
/// fields between their vertices.
struct DisplayGrid {
  Plane plane;
  double sag = 0;
  /// For each of the fields, in their order, and each cell (i + j (nu − 1)): 0 to draw it as
  /// two triangles split along its diagonal from (i, j) to (i + 1, j + 1), 1 along the other.
  std::vector<std::vector<unsigned char>> diagonals;
};

/// The grid for `fields` drawn in `world`, whose units are `worldPerPixel` on the screen:
/// `fixedVertices` a side if it is not 0 (a scene's `mesh`), else one vertex every
/// kPixelsPerVertex pixels of the plot's side, an axis then refined (its cells halved) while
/// the fields at the midpoints of its cells' edges stray more than kLargestSagPixels from the
/// mean of the edge's ends, and both axes while only the cells' centres stray from the better
/// of their two diagonals, along which each cell is then drawn (exact values on the grid of twice
/// the resolution): a plane of a few turns, or a narrow trough, gets the vertices it needs, up to
/// kRefinementBudget times the starting grid's. `sag` says how far the grid returned strays,
/// refined or not.
DisplayGrid displayGrid(const Mechanism& m, const Parametrisation& c, std::span<const Field> fields,
                        const Plane& p, const SurfaceWorld& world, double worldPerPixel,
                        int fixedVertices);

/// A surface over the display grid: points at world (u, v, value), colour scalars `value` =
/// value / unit, and point normals of the height field from the field's analytic gradient
/// (fieldValueAndGradient): exact values and normals at every vertex, none interpolated from a
/// sampling; two triangles a cell, split along the diagonal `diagonals` names (DisplayGrid's,
/// for this field; empty: all along the first). `flat`: every value 0 (a field zero
/// everywhere, whose samples are rounding).
vtkSmartPointer<vtkPolyData> surfaceData(const Mechanism& m, const Parametrisation& c, Field f,
                                         const Plane& display, const SurfaceWorld& world,
                                         std::span<const unsigned char> diagonals = {},
                                         bool flat = false);

}  // namespace loci
