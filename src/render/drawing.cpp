/// @file drawing.cpp
#include "render/drawing.hpp"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

namespace loci {
namespace {

/// `data` in one colour, unlit, lifted by `zLift` in world z.
vtkSmartPointer<vtkActor> unlitActor(vtkPolyData* data, const double colour[3], double zLift) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->LightingOff();
  actor->SetPosition(0, 0, zLift);
  return actor;
}

constexpr const char* kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

}  // namespace

void styleText(vtkTextProperty* t, int size, bool bold) {
  t->SetFontFamily(VTK_FONT_FILE);
  t->SetFontFile(kFontFile);
  t->SetFontSize(size);
  t->SetColor(kBlack[0], kBlack[1], kBlack[2]);
  t->SetBold(bold);
  t->SetItalic(false);
  t->SetShadow(false);
  t->SetFrame(false);
  t->SetBackgroundOpacity(0);
}

void Lines::add(const Vec3& a, const Vec3& b) {
  const vtkIdType ids[2] = {points_->InsertNextPoint(a.data()), points_->InsertNextPoint(b.data())};
  cells_->InsertNextCell(2, ids);
}

vtkSmartPointer<vtkActor> Lines::actor(const double colour[3], double width) const {
  vtkNew<vtkPolyData> data;
  data->SetPoints(points_);
  data->SetLines(cells_);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  return actor;
}

vtkSmartPointer<vtkPolyData> selectCurves(vtkPolyData* curves, Field field, double level,
                                          int representation) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(curves->GetPoints());
  vtkNew<vtkCellArray> lines;
  auto* fieldIds = vtkIntArray::SafeDownCast(curves->GetCellData()->GetArray("field"));
  auto* levels = vtkDoubleArray::SafeDownCast(curves->GetCellData()->GetArray("level"));
  auto* kinds = vtkIntArray::SafeDownCast(curves->GetCellData()->GetArray("representation"));
  vtkCellArray* all = curves->GetLines();
  vtkNew<vtkIdList> ids;
  vtkIdType cell = curves->GetNumberOfVerts();  // the cells: vertices first, then lines
  for (all->InitTraversal(); all->GetNextCell(ids); ++cell)
    if (fieldIds->GetValue(cell) == static_cast<int>(field) && levels->GetValue(cell) == level &&
        (representation < 0 || kinds->GetValue(cell) == representation))
      lines->InsertNextCell(ids);
  out->SetLines(lines);
  return out;
}

vtkSmartPointer<vtkPolyData> thinnedForDrawing(vtkPolyData* curves, double step, double yScale) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(curves->GetPoints());
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdList> ids, kept;
  vtkCellArray* all = curves->GetLines();
  for (all->InitTraversal(); all->GetNextCell(ids);) {
    kept->Reset();
    const vtkIdType n = ids->GetNumberOfIds();
    double last[3];
    for (vtkIdType k = 0; k < n; ++k) {
      double x[3];
      curves->GetPoint(ids->GetId(k), x);
      if (k == 0 || k == n - 1 || std::hypot(x[0] - last[0], yScale * (x[1] - last[1])) >= step) {
        kept->InsertNextId(ids->GetId(k));
        std::copy(x, x + 3, last);
      }
    }
    lines->InsertNextCell(kept);
  }
  out->SetLines(lines);
  return out;
}

vtkSmartPointer<vtkActor> curveActor(vtkPolyData* data, const double colour[3], double width,
                                     double zLift) {
  auto actor = unlitActor(data, colour, zLift);
  actor->GetProperty()->SetLineWidth(width);
  return actor;
}

vtkSmartPointer<vtkActor> discsActor(const std::vector<Vec3>& centres, double radiusX,
                                     double radiusY, const double colour[3], double zLift) {
  constexpr int kSides = 24;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polygons;
  for (const Vec3& c : centres) {
    polygons->InsertNextCell(kSides);
    for (int k = 0; k < kSides; ++k) {
      const double a = 2 * 3.14159265358979323846 * k / kSides;
      polygons->InsertCellPoint(points->InsertNextPoint(c[0] + radiusX * std::cos(a),
                                                        c[1] + radiusY * std::sin(a), c[2]));
    }
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(polygons);
  return unlitActor(data, colour, zLift);
}

}  // namespace loci
