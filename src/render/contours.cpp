/// @file contours.cpp
#include "render/contours.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkContourFilter.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStripper.h>

#include <algorithm>
#include <cmath>

#include "fields/refine.hpp"
#include "kinematics/inverse_position.hpp"
#include "kinematics/parametrisation.hpp"

namespace loci {
namespace {

double maxAbsOf(const std::vector<double>& values) {
  double m = 0;
  for (double x : values) m = std::max(m, std::abs(x));
  return m;
}

/// The polylines of marching squares on one field at one level, as lists of (u, v).
std::vector<std::vector<Vec2>> gridContours(vtkImageData* image, Field field, double level) {
  vtkNew<vtkContourFilter> contour;
  contour->SetInputData(image);
  contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                  std::string(fieldName(field)).c_str());
  contour->SetValue(0, level);
  contour->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  contour->ComputeScalarsOff();
  vtkNew<vtkStripper> stripper;  // segments sharing a vertex → polylines
  stripper->SetInputConnection(contour->GetOutputPort());
  stripper->JoinContiguousSegmentsOn();
  stripper->Update();
  vtkPolyData* strips = stripper->GetOutput();

  std::vector<std::vector<Vec2>> polylines;
  vtkCellArray* lines = strips->GetLines();
  vtkNew<vtkIdList> ids;
  for (lines->InitTraversal(); lines->GetNextCell(ids);) {
    std::vector<Vec2>& polyline = polylines.emplace_back();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      double x[3];
      strips->GetPoint(ids->GetId(k), x);
      polyline.emplace_back(x[0], x[1]);
    }
  }
  return polylines;
}

}  // namespace

vtkSmartPointer<vtkImageData> toImageData(const SampledPlane& sampled) {
  const Plane& p = sampled.plane;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(p.uCount(), p.vCount(), 1);
  image->SetOrigin(p.uRange[0], p.vRange[0], 0);
  image->SetSpacing(p.uSpacing(), p.vSpacing(), 1);
  for (Field f : kAllFields) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(std::string(fieldName(f)).c_str());
    const std::vector<double>& values = sampled[f];
    array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
    std::copy(values.begin(), values.end(), array->GetPointer(0));
    image->GetPointData()->AddArray(array);
  }
  image->GetPointData()->SetActiveScalars(std::string(fieldName(Field::DetD)).c_str());
  return image;
}

vtkSmartPointer<vtkPolyData> levelCurves(const SampledPlane& sampled, vtkImageData* image,
                                         const Manipulator& m, const Parametrisation& c,
                                         Field field, const std::vector<double>& levels) {
  const Plane& plane = sampled.plane;
  const double cell = std::max(plane.uSpacing(), plane.vSpacing());

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> fieldIds, representation;
  fieldIds->SetName("field");
  representation->SetName("representation");
  vtkNew<vtkDoubleArray> levelValues;
  levelValues->SetName("level");
  std::array<vtkNew<vtkDoubleArray>, 3> lengths;
  for (int i = 0; i < 3; ++i) lengths[i]->SetName(("L" + std::to_string(i + 1)).c_str());

  for (double level : levels) {
    // The curve families to trace: det D = 0 as its two factors' zero sets (see the header).
    std::vector<Field> traced{field};
    if (const auto& factors = describe(field).zeroSetFactors; factors && level == 0)
      traced = {(*factors)[0], (*factors)[1]};
    for (Field piece : traced) {
      const LevelCurve curve{m, c, plane, piece, level};
      const double tolerance = levelTolerance(piece, maxAbsOf(sampled[piece]));
      for (const std::vector<Vec2>& polyline : gridContours(image, piece, level)) {
        vtkNew<vtkIdList> ids;
        for (Vec2 uv : polyline) {
          refineOntoLevel(curve, uv, tolerance, cell);
          ids->InsertNextId(points->InsertNextPoint(uv[0], uv[1], 0.0));
          const Vec3 l =
              actuatorLengths(m, orientation(c, radians(plane.angles(uv[0], uv[1]))).rotation);
          for (int i = 0; i < 3; ++i) lengths[i]->InsertNextValue(l[i]);
        }
        lines->InsertNextCell(ids);
        fieldIds->InsertNextValue(static_cast<int>(field));
        levelValues->InsertNextValue(level);
        representation->InsertNextValue(piece == Field::DetE ? 1 : 0);  // the angles' own factor
      }
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetLines(lines);
  out->GetCellData()->AddArray(fieldIds);
  out->GetCellData()->AddArray(levelValues);
  out->GetCellData()->AddArray(representation);
  for (auto& a : lengths) out->GetPointData()->AddArray(a);
  return out;
}

}  // namespace loci
