/// @file drawing.hpp
/// @brief What every panel draws with: the palette, text actors in DejaVu Sans, line actors,
/// and the selection of a figure's curves.
#pragma once

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "fields/field.hpp"
#include "kinematics/types.hpp"

class vtkActor;
class vtkPolyData;
class vtkTextProperty;

namespace loci {

/// Okabe & Ito's colour-blind-safe palette: blue, vermillion, bluish green; black and greys.
inline constexpr double kBlue[3] = {0.0, 0.447, 0.698};
inline constexpr double kVermillion[3] = {0.835, 0.369, 0.0};
inline constexpr double kGreen[3] = {0.0, 0.620, 0.451};
inline constexpr double kBlack[3] = {0.0, 0.0, 0.0};
inline constexpr double kWhite[3] = {1.0, 1.0, 1.0};
inline constexpr double kGrey[3] = {0.55, 0.55, 0.55};
/// Type I loci (det C = 0, a leg of no length): vermillion, apart from the blue of the type II
/// loci, the grey of the parametrisation's and the purples of other levels.
inline constexpr const double* kTypeIColour = kVermillion;
inline constexpr double kLightGrey[3] = {0.8, 0.8, 0.8};  // grid lines: opaque, no translucency
inline const double* const kSeriesColours[3] = {kBlue, kVermillion, kGreen};

/// Black DejaVu Sans (it has the Greek letters and sub- and superscript digits of the labels) at
/// `size` points, no shadow, frame or background.
void styleText(vtkTextProperty* t, int size, bool bold = false);

/// Line segments as one actor.
class Lines {
 public:
  void add(const Vec3& a, const Vec3& b);
  vtkSmartPointer<vtkActor> actor(const double colour[3], double width) const;

 private:
  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> cells_;
};

/// The curves of `curves` (levelCurves' output) whose cell arrays say (field, level[,
/// representation]).
vtkSmartPointer<vtkPolyData> selectCurves(vtkPolyData* curves, Field field, double level,
                                          int representation = -1);

/// `curves` for drawing: each polyline keeps its ends and only the vertices at least `step`
/// (world units, y counted `yScale` times) from the last one kept. Lines of many sub-pixel
/// segments come out beaded from llvmpipe; the data files keep every vertex.
vtkSmartPointer<vtkPolyData> thinnedForDrawing(vtkPolyData* curves, double step, double yScale = 1);

/// Polylines in one colour and width, unlit, lifted by `zLift` in world z.
vtkSmartPointer<vtkActor> curveActor(vtkPolyData* data, const double colour[3], double width,
                                     double zLift = 0);

/// Filled discs (24-gons) at `centres`, `radiusX` by `radiusY` world units (one pixel's worth in
/// each, so that a stretched axis leaves them round), unlit, lifted by `zLift` in world z.
vtkSmartPointer<vtkActor> discsActor(const std::vector<Vec3>& centres, double radiusX,
                                     double radiusY, const double colour[3], double zLift = 0);

}  // namespace loci
