/// @file surface_panel.cpp
/// @brief The `surface` panel kind: fields as surfaces over the plane in one 3D plot — one
/// signed field (a determinant) colour-mapped about zero with its zero level drawn on it, or one
/// to three lengths, one colour each on a shared axis, with a legend.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkColorSeries.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "figure/panel_kind.hpp"
#include "figure/ticks.hpp"
#include "figure/titles.hpp"
#include "render/draining_mapper.hpp"
#include "render/drawing.hpp"
#include "render/figure.hpp"

namespace loci {
namespace {

struct ZAxis {
  double offset = 0, scale = 1;  // world z = (value − offset) · scale
  double unit = 1;               // tick labels show value / unit
  std::string title;
};

/// A surface over the grid: points (u, v, world z), colour scalars = value / unit, and point
/// normals of the height field by central differences (one-sided at the edges).
vtkSmartPointer<vtkPolyData> surfaceData(const SampledPlane& s, Field f, const ZAxis& z) {
  const Plane& p = s.plane;
  const int nu = p.uCount(), nv = p.vCount();
  const std::vector<double>& values = s[f];
  const auto height = [&](int i, int j) {
    return (values[static_cast<std::size_t>(j) * nu + i] - z.offset) * z.scale;
  };
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(static_cast<vtkIdType>(values.size()));
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("value");
  scalars->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const vtkIdType k = static_cast<vtkIdType>(j) * nu + i;
      points->SetPoint(k, p.u(i), p.v(j), height(i, j));
      scalars->SetValue(k, values[k] / z.unit);
      const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, nu - 1);
      const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, nv - 1);
      const Vec3 n = Vec3(-(height(i1, j) - height(i0, j)) / (p.u(i1) - p.u(i0)),
                          -(height(i, j1) - height(i, j0)) / (p.v(j1) - p.v(j0)), 1.0)
                         .normalized();
      normals->SetTuple3(k, n[0], n[1], n[2]);
    }
  vtkNew<vtkCellArray> quads;
  quads->AllocateExact((nu - 1) * (nv - 1), 4 * (nu - 1) * (nv - 1));
  for (int j = 0; j + 1 < nv; ++j)
    for (int i = 0; i + 1 < nu; ++i) {
      const vtkIdType a = static_cast<vtkIdType>(j) * nu + i;
      const vtkIdType quad[4] = {a, a + 1, a + 1 + nu, a + nu};
      quads->InsertNextCell(4, quad);
    }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(quads);
  surface->GetPointData()->SetScalars(scalars);
  surface->GetPointData()->SetNormals(normals);
  return surface;
}

/// A box with labelled ticks on three edges: u along the front, v along the right side, z up
/// the front-left corner, for a camera looking from (+u, −v, +z).
/// Returns the bounds of the box and its label anchors, for framing the camera (the labels are
/// 2D overlays, which VTK leaves out of a renderer's bounds).
std::array<double, 6> addAxes3D(vtkRenderer* r, const Plane& p, const Parametrisation& c,
                                const ZAxis& z, double zLo, double zHi) {
  const double u0 = p.uRange[0], u1 = p.uRange[1], v0 = p.vRange[0], v1 = p.vRange[1];
  const double w0 = (zLo - z.offset) * z.scale, w1 = (zHi - z.offset) * z.scale;
  const double tick = 0.02 * std::max(u1 - u0, v1 - v0);
  Lines box, grid;
  // Floor and the two back walls.
  box.add({u0, v0, w0}, {u1, v0, w0});
  box.add({u1, v0, w0}, {u1, v1, w0});
  box.add({u1, v1, w0}, {u0, v1, w0});
  box.add({u0, v1, w0}, {u0, v0, w0});
  box.add({u0, v0, w0}, {u0, v0, w1});
  box.add({u0, v1, w0}, {u0, v1, w1});
  box.add({u1, v1, w0}, {u1, v1, w1});
  box.add({u0, v1, w1}, {u1, v1, w1});
  box.add({u0, v0, w1}, {u0, v1, w1});
  const int labelSize = 15, titleSize = 17;
  for (double u : angleTicks(p.uRange)) {
    box.add({u, v0, w0}, {u, v0 - tick, w0});
    grid.add({u, v1, w0}, {u, v1, w1});
    grid.add({u, v0, w0}, {u, v1, w0});
    r->AddActor2D(label3D(formatNumber(u), labelSize, {u, v0 - 2.5 * tick, w0}, VTK_TEXT_CENTERED,
                          VTK_TEXT_TOP));
  }
  for (double v : angleTicks(p.vRange)) {
    box.add({u1, v, w0}, {u1 + tick, v, w0});
    grid.add({u0, v, w0}, {u0, v, w1});
    grid.add({u0, v, w0}, {u1, v, w0});
    r->AddActor2D(
        label3D(formatNumber(v), labelSize, {u1 + 2.5 * tick, v, w0}, VTK_TEXT_LEFT, VTK_TEXT_TOP));
  }
  for (double value : ticks(zLo, zHi, niceStep((zHi - zLo) / z.unit, 6) * z.unit)) {
    const double w = (value - z.offset) * z.scale;
    box.add({u0, v0, w}, {u0 - tick, v0, w});
    grid.add({u0, v0, w}, {u0, v1, w});
    grid.add({u0, v1, w}, {u1, v1, w});
    r->AddActor2D(label3D(formatNumber(value / z.unit), labelSize, {u0 - 2 * tick, v0, w},
                          VTK_TEXT_RIGHT, VTK_TEXT_CENTERED));
  }
  r->AddActor2D(label3D(coordinateAxisLabel(c, p.uAxis()), titleSize,
                        {0.5 * (u0 + u1), v0 - 9 * tick, w0}, VTK_TEXT_CENTERED, VTK_TEXT_TOP));
  r->AddActor2D(label3D(coordinateAxisLabel(c, p.vAxis()), titleSize,
                        {u1 + 9 * tick, 0.5 * (v0 + v1), w0}, VTK_TEXT_LEFT, VTK_TEXT_TOP));
  r->AddActor2D(
      label3D(z.title, titleSize, {u0, v0, w1 + 6 * tick}, VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM));
  r->AddActor(box.actor(kBlack, 1.5));
  r->AddActor(grid.actor(kLightGrey, 0.8));
  // Text hangs below and beside its anchor: leave room for it.
  return {u0 - 4 * tick, u1 + 12 * tick, v0 - 12 * tick, v1, w0 - 4 * tick, w1 + 8 * tick};
}

void cameraFor3D(vtkRenderer* r, const Plane& p, double wMid, std::array<double, 6> bounds) {
  const Vec3 centre(0.5 * (p.uRange[0] + p.uRange[1]), 0.5 * (p.vRange[0] + p.vRange[1]), wMid);
  const double az = radians(37.5), el = radians(28.0);
  const Vec3 direction(std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el));
  vtkCamera* camera = r->GetActiveCamera();
  camera->SetFocalPoint(centre.data());
  const Vec3 eye = centre + 4.0 * (p.uRange[1] - p.uRange[0]) * direction;
  camera->SetPosition(eye.data());
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(20);
  r->ResetCamera(bounds.data());
  camera->Zoom(1.2);
  r->ResetCameraClippingRange();
}

/// A diverging map over [lo, hi], neutral at the middle.
vtkSmartPointer<vtkColorTransferFunction> divergingColours(ColourMap map, double lo, double hi) {
  auto colours = vtkSmartPointer<vtkColorTransferFunction>::New();
  if (map == ColourMap::CoolWarm) {
    // Moreland's cool-warm in VTK's diverging colour space: perceptually ordered on each side
    // of a neutral zero, and legible with red-green colour blindness.
    colours->SetColorSpaceToDiverging();
    colours->AddRGBPoint(lo, 0.230, 0.299, 0.754);
    colours->AddRGBPoint(hi, 0.706, 0.016, 0.150);
  } else {
    // ColorBrewer's PuOr, 11 classes, as a continuous map (purple negative, orange positive).
    vtkNew<vtkColorSeries> series;
    series->SetColorScheme(vtkColorSeries::BREWER_DIVERGING_PURPLE_ORANGE_11);
    const int n = series->GetNumberOfColors();
    colours->SetColorSpaceToLab();
    for (int k = 0; k < n; ++k) {
      const vtkColor3ub c = series->GetColor(n - 1 - k);
      colours->AddRGBPoint(lo + (hi - lo) * k / (n - 1), c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
    }
  }
  colours->Build();
  return colours;
}

void drawSurfaces(vtkRenderer* r, const Panel& panel, const Scene& scene, const Figure& fig) {
  const SampledPlane& s = fig.plane();
  const ColourMap colourMap = scene.colourMap;
  const Parametrisation& c = *scene.parametrisation;
  const Plane& p = s.plane;
  const double span = std::max(p.uRange[1] - p.uRange[0], p.vRange[1] - p.vRange[0]);

  if (panel.fields.size() == 1 && describe(panel.fields[0]).signedAboutZero) {
    // A determinant: symmetric diverging colours about zero, the zero level on the surface.
    const Field f = panel.fields[0];
    double maxAbs = 0;
    for (double x : s[f]) maxAbs = std::max(maxAbs, std::abs(x));
    if (!(maxAbs > 0)) maxAbs = 1;
    const int exponent = static_cast<int>(std::floor(std::log10(maxAbs)));
    ZAxis z;
    z.unit = std::pow(10.0, exponent);
    z.scale = 0.32 * span / maxAbs;
    // The unit of the labels: ×10^k mm⁶ (det E is a pure number).
    std::string unit = exponent == 0 ? "" : "×10" + superscript(exponent);
    if (f != Field::DetE) unit += unit.empty() ? "mm⁶" : " mm⁶";
    z.title = std::string(describe(f).label) + (unit.empty() ? "" : " (" + unit + ")");
    const double top = std::ceil(maxAbs / z.unit / niceStep(maxAbs / z.unit, 3)) *
                       niceStep(maxAbs / z.unit, 3) * z.unit;

    vtkSmartPointer<vtkColorTransferFunction> colours =
        divergingColours(colourMap, -top / z.unit, top / z.unit);
    vtkNew<vtkLookupTable> table;
    table->SetNumberOfTableValues(256);
    table->SetRange(-top / z.unit, top / z.unit);
    for (int k = 0; k < 256; ++k) {
      double rgb[3];
      colours->GetColor(-top / z.unit + 2 * top / z.unit * k / 255.0, rgb);
      table->SetTableValue(k, rgb[0], rgb[1], rgb[2], 1.0);
    }

    vtkNew<DrainingPolyDataMapper> mapper;
    mapper->SetInputData(surfaceData(s, f, z));
    mapper->SetLookupTable(table);
    mapper->SetScalarRange(-top / z.unit, top / z.unit);
    mapper->SetInterpolateScalarsBeforeMapping(true);
    mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(2, 2);
    vtkNew<vtkActor> surface;
    surface->SetMapper(mapper);
    surface->GetProperty()->SetAmbient(0.35);
    surface->GetProperty()->SetDiffuse(0.65);
    surface->GetProperty()->SetSpecular(0.05);
    r->AddActor(surface);

    // The zero level on the surface (z = 0 there), as in the contour panel.
    r->AddActor(curveActor(selectCurves(fig.curves, f, 0.0), kBlack, 2.0));

    const std::array<double, 6> bounds = addAxes3D(r, p, c, z, -top, top);

    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(table);
    bar->SetTitle((std::string(describe(f).label) + (unit.empty() ? "" : "\n" + unit)).c_str());
    vtkNew<vtkDoubleArray> barLabels;
    for (double value : ticks(-top, top, niceStep(2 * top / z.unit, 6) * z.unit))
      barLabels->InsertNextValue(value / z.unit);
    bar->SetUseCustomLabels(true);
    bar->SetCustomLabels(barLabels);
    bar->SetLabelFormat("%.1f");
    bar->SetUnconstrainedFontSize(true);
    styleText(bar->GetTitleTextProperty(), 16);
    styleText(bar->GetLabelTextProperty(), 15);
    bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    bar->SetPosition(0.88, 0.12);
    bar->SetWidth(0.1);
    bar->SetHeight(0.72);
    bar->SetBarRatio(0.3);
    bar->SetTextPad(6);
    r->AddActor2D(bar);
    cameraFor3D(r, p, 0, bounds);
    return;
  }

  // Lengths: one solid colour per field, a shared z axis in mm, and a legend.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Field f : panel.fields)
    for (double x : s[f]) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  const double step = niceStep(hi - lo, 6);
  lo = std::floor(lo / step) * step;
  hi = std::ceil(hi / step) * step;
  ZAxis z;
  z.offset = lo;
  z.scale = 0.6 * span / (hi - lo);
  z.title = "length (mm)";
  vtkNew<vtkLegendBoxActor> legend;
  legend->SetNumberOfEntries(static_cast<int>(panel.fields.size()));
  vtkNew<vtkPolyData> square;  // the legend's colour swatch
  {
    vtkNew<vtkPoints> corners;
    for (const auto& [x, y] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}})
      corners->InsertNextPoint(x, y, 0);
    vtkNew<vtkCellArray> polys;
    const vtkIdType quad[4] = {0, 1, 2, 3};
    polys->InsertNextCell(4, quad);
    square->SetPoints(corners);
    square->SetPolys(polys);
  }
  for (std::size_t k = 0; k < panel.fields.size(); ++k) {
    const Field f = panel.fields[k];
    const double* colour = kSeriesColours[k % 3];
    vtkNew<DrainingPolyDataMapper> mapper;
    mapper->SetInputData(surfaceData(s, f, z));
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> surface;
    surface->SetMapper(mapper);
    surface->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    surface->GetProperty()->SetAmbient(0.3);
    surface->GetProperty()->SetDiffuse(0.7);
    r->AddActor(surface);
    double rgb[3] = {colour[0], colour[1], colour[2]};
    legend->SetEntry(static_cast<int>(k), square,
                     (std::string(describe(f).label) + " (mm)").c_str(), rgb);
  }
  styleText(legend->GetEntryTextProperty(), 16);
  legend->BorderOff();
  legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  legend->GetPositionCoordinate()->SetValue(0.84, 0.72);
  legend->GetPosition2Coordinate()->SetValue(0.14, 0.16);
  r->AddActor2D(legend);
  cameraFor3D(r, p, 0.5 * (hi - lo) * z.scale, addAxes3D(r, p, c, z, lo, hi));
}

class SurfacePanel final : public PanelKind {
 public:
  std::string_view name() const override { return "surface"; }
  std::string_view meaning() const override {
    return "The fields as surfaces over the plane in a 3D plot: one determinant, colour-mapped "
           "about zero with its zero level drawn on it, or one to three lengths, one colour each, "
           "with a legend.";
  }
  DomainKind domain() const override { return DomainKind::Plane; }
  std::span<const SceneKey> keys() const override { return {}; }

  void check(const Panel& panel, const PanelProblem& problem) const override {
    const bool anySigned = std::any_of(panel.fields.begin(), panel.fields.end(),
                                       [](Field f) { return describe(f).signedAboutZero; });
    if (anySigned && panel.fields.size() != 1)
      problem("fields", "a surface panel draws one determinant, or one to three lengths");
    else if (panel.fields.size() > 3)
      problem("fields", "at most three lengths in one panel");
  }

  std::vector<CurveRequest> curves(const Panel& panel) const override {
    if (panel.fields.size() == 1 && describe(panel.fields[0]).signedAboutZero)
      return {{panel.fields[0], 0.0}};
    return {};
  }

  // Points, normals, colours, quads and their GPU copies per sample and surface: measured, a
  // figure of three surfaces at 0.5° (721²) peaks at 616 MiB.
  double estimateBytes(const Panel& panel, double samples) const override {
    return 220 * samples * static_cast<double>(panel.fields.size());
  }

  std::string titlePhrase(const Panel& panel) const override {
    std::string fields;
    for (std::size_t k = 0; k < panel.fields.size(); ++k)
      fields += (k == 0                         ? ""
                 : k + 1 == panel.fields.size() ? " and "
                                                : ", ") +
                std::string(describe(panel.fields[k]).label);
    return fields;
  }

  void draw(vtkRenderer* renderer, const Panel& panel, const Scene& scene, const Figure& figure,
            const PanelFrame&) const override {
    drawSurfaces(renderer, panel, scene, figure);
  }
};

}  // namespace

const PanelKind& surfacePanelKind() {
  static const SurfacePanel kind;
  return kind;
}

}  // namespace loci
