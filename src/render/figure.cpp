/// @file figure.cpp
/// @brief Panels drawn with VTK: surfaces with 3D axes and a colour bar, level curves with 2D
/// axes, a title; stacked viewports in one render window.
#include "render/figure.hpp"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorSeries.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "render/offscreen_window.hpp"

namespace loci {
namespace {

// ---------------------------------------------------------------------------------------------
// Style

/// DejaVu Sans has the Greek letters and sub- and superscript digits of the labels.
constexpr const char* kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Okabe & Ito's colour-blind-safe palette: blue, vermillion, bluish green; black.
constexpr double kBlue[3] = {0.0, 0.447, 0.698};
constexpr double kVermillion[3] = {0.835, 0.369, 0.0};
constexpr double kGreen[3] = {0.0, 0.620, 0.451};
constexpr double kBlack[3] = {0.0, 0.0, 0.0};
constexpr double kGrey[3] = {0.55, 0.55, 0.55};
constexpr double kLightGrey[3] = {0.8, 0.8, 0.8};  // grid lines: opaque, so no translucent pass
const double* const kSeriesColours[3] = {kBlue, kVermillion, kGreen};

void styleText(vtkTextProperty* t, int size, bool bold = false) {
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

// ---------------------------------------------------------------------------------------------
// Labels

const char* const kThetaLabels[3] = {"θ₁", "θ₂", "θ₃"};

std::string fieldLabel(Field f) {
  return std::string(describe(f).label);
}

/// A number for a label, with a true minus sign (U+2212) rather than a hyphen.
std::string formatNumber(double x, const char* format = "%g") {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, std::abs(x) < 1e-300 ? 0.0 : std::abs(x));
  return (x < 0 ? "−" : "") + std::string(buffer);
}

std::string superscript(int n) {
  static const char* const digits[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string s = n < 0 ? "⁻" : "";
  for (char ch : std::to_string(std::abs(n))) s += digits[ch - '0'];
  return s;
}

std::string planeLabel(const Plane& p) {
  return std::string("over (") + kThetaLabels[p.uAxis()] + ", " + kThetaLabels[p.vAxis()] +
         ") at " + kThetaLabels[p.fixedAxis] + " = " + formatNumber(p.fixedDeg) + "°";
}

/// A "nice" tick step for a range: 1, 2, 2.5 or 5 × 10^k giving at most about `count` ticks.
double niceStep(double range, int count) {
  const double raw = range / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw) return m * magnitude;
  return 10 * magnitude;
}

std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> t;
  for (double x = std::ceil(lo / step - 1e-9) * step; x <= hi + 1e-9 * step; x += step)
    t.push_back(std::abs(x) < 1e-12 * step ? 0.0 : x);
  return t;
}

/// Ticks of an angle axis: every 60° over a 360° range, otherwise a nice step.
std::vector<double> angleTicks(const std::array<double, 2>& range) {
  const double span = range[1] - range[0];
  const double step = span > 180 ? 60 : span > 90 ? 30 : niceStep(span, 6);
  return ticks(range[0], range[1], step);
}

// ---------------------------------------------------------------------------------------------
// Small builders

vtkSmartPointer<vtkTextActor> screenText(const std::string& text, int size, double x, double y,
                                         int justification, bool bold = false) {
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(text.c_str());
  styleText(actor->GetTextProperty(), size, bold);
  actor->GetTextProperty()->SetJustification(justification);
  actor->GetTextProperty()->SetVerticalJustificationToCentered();
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->SetPosition(x, y);
  return actor;
}

/// A text anchored at a world point: its justification says which side of the point it is.
vtkSmartPointer<vtkTextActor> worldText(const std::string& text, int size, double x, double y,
                                        int justification, int verticalJustification) {
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(text.c_str());
  styleText(actor->GetTextProperty(), size);
  actor->GetTextProperty()->SetJustification(justification);
  actor->GetTextProperty()->SetVerticalJustification(verticalJustification);
  actor->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  actor->GetPositionCoordinate()->SetValue(x, y, 0);
  return actor;
}

/// A label anchored at a 3D world point and drawn as a 2D overlay: always legible, never hidden
/// by a surface, and no translucent geometry (which would cost VTK 9.1 an order-independent
/// translucency pass per renderer).
vtkSmartPointer<vtkTextActor> label3D(const std::string& text, int size, const Vec3& at,
                                      int justification, int verticalJustification) {
  auto actor = worldText(text, size, at[0], at[1], justification, verticalJustification);
  actor->GetPositionCoordinate()->SetValue(at[0], at[1], at[2]);
  return actor;
}

/// Line segments as one actor.
class Lines {
 public:
  void add(const Vec3& a, const Vec3& b) {
    const vtkIdType ids[2] = {points_->InsertNextPoint(a.data()),
                              points_->InsertNextPoint(b.data())};
    cells_->InsertNextCell(2, ids);
  }
  vtkSmartPointer<vtkActor> actor(const double colour[3], double width) const {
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

 private:
  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> cells_;
};

/// The curves of `curves` whose cell arrays say (field, level[, representation]).
vtkSmartPointer<vtkPolyData> selectCurves(vtkPolyData* curves, Field field, double level,
                                          int representation = -1) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(curves->GetPoints());
  vtkNew<vtkCellArray> lines;
  auto* fieldIds = vtkIntArray::SafeDownCast(curves->GetCellData()->GetArray("field"));
  auto* levels = vtkDoubleArray::SafeDownCast(curves->GetCellData()->GetArray("level"));
  auto* kinds = vtkIntArray::SafeDownCast(curves->GetCellData()->GetArray("representation"));
  vtkCellArray* all = curves->GetLines();
  vtkNew<vtkIdList> ids;
  vtkIdType cell = 0;
  for (all->InitTraversal(); all->GetNextCell(ids); ++cell)
    if (fieldIds->GetValue(cell) == static_cast<int>(field) && levels->GetValue(cell) == level &&
        (representation < 0 || kinds->GetValue(cell) == representation))
      lines->InsertNextCell(ids);
  out->SetLines(lines);
  return out;
}

vtkSmartPointer<vtkActor> curveActor(vtkPolyData* data, const double colour[3], double width,
                                     double zLift = 0) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  actor->SetPosition(0, 0, zLift);
  return actor;
}

// ---------------------------------------------------------------------------------------------
// Surface panel: one determinant colour-mapped with its zero level, or several lengths.

struct ZAxis {
  double offset = 0, scale = 1;  // world z = (value − offset) · scale
  double unit = 1;               // tick labels show value / unit
  std::string title;
};

/// A mapper that waits, once it has drawn, until llvmpipe has rasterized what it drew
/// (WaitForCompletion, a glFinish). Otherwise the triangles of all a panel's surfaces are
/// binned ahead of the rasterizer threads, and llvmpipe holds them all at once: fig05 (three
/// surfaces, 780,000 triangles) peaked at 332–388 MiB alone, 277 MiB with this, for 0.06 s
/// more over the 12-figure batch (BENCHMARKS.md).
class DrainingPolyDataMapper : public vtkOpenGLPolyDataMapper {
 public:
  static DrainingPolyDataMapper* New();
  vtkTypeMacro(DrainingPolyDataMapper, vtkOpenGLPolyDataMapper)
  void RenderPiece(vtkRenderer* renderer, vtkActor* actor) override {
    Superclass::RenderPiece(renderer, actor);
    renderer->GetRenderWindow()->WaitForCompletion();
  }

 protected:  // reference-counted, as every VTK object: made by New() only
  DrainingPolyDataMapper() = default;
  ~DrainingPolyDataMapper() override = default;
};
vtkStandardNewMacro(DrainingPolyDataMapper);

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
std::array<double, 6> addAxes3D(vtkRenderer* r, const Plane& p, const ZAxis& z, double zLo,
                                double zHi) {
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
  r->AddActor2D(label3D(std::string(kThetaLabels[p.uAxis()]) + " (deg)", titleSize,
                        {0.5 * (u0 + u1), v0 - 9 * tick, w0}, VTK_TEXT_CENTERED, VTK_TEXT_TOP));
  r->AddActor2D(label3D(std::string(kThetaLabels[p.vAxis()]) + " (deg)", titleSize,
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

void surfacePanel(vtkRenderer* r, const Panel& panel, const Figure& fig, ColourMap colourMap) {
  const SampledPlane& s = fig.sampled;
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
    z.title = fieldLabel(f) + (unit.empty() ? "" : " (" + unit + ")");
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

    const std::array<double, 6> bounds = addAxes3D(r, p, z, -top, top);

    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(table);
    bar->SetTitle((fieldLabel(f) + (unit.empty() ? "" : "\n" + unit)).c_str());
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
    legend->SetEntry(static_cast<int>(k), square, (fieldLabel(f) + " (mm)").c_str(), rgb);
  }
  styleText(legend->GetEntryTextProperty(), 16);
  legend->BorderOff();
  legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  legend->GetPositionCoordinate()->SetValue(0.84, 0.72);
  legend->GetPosition2Coordinate()->SetValue(0.14, 0.16);
  r->AddActor2D(legend);
  cameraFor3D(r, p, 0.5 * (hi - lo) * z.scale, addAxes3D(r, p, z, lo, hi));
}

// ---------------------------------------------------------------------------------------------
// Contour panel: level curves in the plane, equal aspect, 2D axes.

void contourPanel(vtkRenderer* r, const Panel& panel, const Figure& fig, double viewportAspect) {
  const Plane& p = fig.sampled.plane;
  const double u0 = p.uRange[0], u1 = p.uRange[1], v0 = p.vRange[0], v1 = p.vRange[1];
  const double span = std::max(u1 - u0, v1 - v0);
  const double tick = 0.015 * span;

  const Field f = panel.fields[0];
  bool representationLines = false;
  for (std::size_t k = 0; k < panel.levels.size(); ++k) {
    const double* colour = panel.levels.size() == 1 ? kBlue : kSeriesColours[k % 3];
    r->AddActor(curveActor(selectCurves(fig.curves, f, panel.levels[k], 0), colour, 2.0));
    vtkSmartPointer<vtkPolyData> angles = selectCurves(fig.curves, f, panel.levels[k], 1);
    representationLines = representationLines || angles->GetNumberOfLines() > 0;
    r->AddActor(curveActor(angles, kGrey, 2.0));
  }

  Lines frame;
  frame.add({u0, v0, 0}, {u1, v0, 0});
  frame.add({u1, v0, 0}, {u1, v1, 0});
  frame.add({u1, v1, 0}, {u0, v1, 0});
  frame.add({u0, v1, 0}, {u0, v0, 0});
  const int labelSize = 15, titleSize = 17;
  for (double u : angleTicks(p.uRange)) {
    frame.add({u, v0, 0}, {u, v0 + tick, 0});
    frame.add({u, v1, 0}, {u, v1 - tick, 0});
    r->AddActor2D(
        worldText(formatNumber(u), labelSize, u, v0 - tick, VTK_TEXT_CENTERED, VTK_TEXT_TOP));
  }
  for (double v : angleTicks(p.vRange)) {
    frame.add({u0, v, 0}, {u0 + tick, v, 0});
    frame.add({u1, v, 0}, {u1 - tick, v, 0});
    r->AddActor2D(
        worldText(formatNumber(v), labelSize, u0 - tick, v, VTK_TEXT_RIGHT, VTK_TEXT_CENTERED));
  }
  r->AddActor(frame.actor(kBlack, 1.5));
  r->AddActor2D(worldText(std::string(kThetaLabels[p.uAxis()]) + " (deg)", titleSize,
                          0.5 * (u0 + u1), v0 - 0.1 * span, VTK_TEXT_CENTERED, VTK_TEXT_TOP));
  auto vTitle = worldText(std::string(kThetaLabels[p.vAxis()]) + " (deg)", titleSize,
                          u0 - 0.12 * span, 0.5 * (v0 + v1), VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM);
  vTitle->GetTextProperty()->SetOrientation(90);
  r->AddActor2D(vTitle);

  std::string heading;
  if (!describe(f).signedAboutZero) {
    for (double level : panel.levels)
      heading += (heading.empty() ? "" : ", ") + fieldLabel(f) + " = " +
                 formatNumber(level, "%.4f") + " mm";
  } else {
    heading = "Singularity loci, " + fieldLabel(f) + " = " + formatNumber(panel.levels[0]);
  }
  if (!representationLines) {
    r->AddActor2D(worldText(heading, titleSize, 0.5 * (u0 + u1), v1 + 0.03 * span,
                            VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM));
  } else {
    // Which zero lines belong to the manipulator and which to the angles (det E = cos θ2).
    r->AddActor2D(
        worldText(heading, titleSize, u0, v1 + 0.03 * span, VTK_TEXT_LEFT, VTK_TEXT_BOTTOM));
    auto own = worldText("━ det[D_ω] = 0: the manipulator", labelSize, u1, v1 + 0.075 * span,
                         VTK_TEXT_RIGHT, VTK_TEXT_BOTTOM);
    own->GetTextProperty()->SetColor(kBlue[0], kBlue[1], kBlue[2]);
    r->AddActor2D(own);
    auto angles = worldText("━ det E = 0: the angles only", labelSize, u1, v1 + 0.025 * span,
                            VTK_TEXT_RIGHT, VTK_TEXT_BOTTOM);
    angles->GetTextProperty()->SetColor(kGrey[0], kGrey[1], kGrey[2]);
    r->AddActor2D(angles);
  }

  // Parallel projection framing the square plus margins for labels; equal aspect.
  vtkCamera* camera = r->GetActiveCamera();
  camera->ParallelProjectionOn();
  const double cu = 0.5 * (u0 + u1) - 0.035 * span, cv = 0.5 * (v0 + v1) - 0.02 * span;
  camera->SetFocalPoint(cu, cv, 0);
  camera->SetPosition(cu, cv, 10 * span);
  camera->SetViewUp(0, 1, 0);
  const double halfHeight = 0.5 * 1.32 * (v1 - v0);
  const double halfWidth = 0.5 * 1.32 * (u1 - u0);
  camera->SetParallelScale(std::max(halfHeight, halfWidth / viewportAspect));
  r->ResetCameraClippingRange(u0 - span, u1 + span, v0 - span, v1 + span, -span, span);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::string defaultTitle(const Scene& scene) {
  std::string what;
  bool lengths = true;
  for (const Panel& panel : scene.panels)
    for (Field f : panel.fields) lengths = lengths && !describe(f).signedAboutZero;
  if (lengths) {
    bool contours = false;
    for (const Panel& panel : scene.panels) contours = contours || panel.kind == PanelKind::Contour;
    what = contours ? "Level curves of the actuator lengths" : "Actuator lengths L₁, L₂, L₃";
  } else {
    what = fieldLabel(scene.panels.empty() ? Field::DetD : scene.panels[0].fields[0]) +
           " and its zero loci";
  }
  return what + " " + planeLabel(scene.plane) + ", " + std::string(scene.convention->name) +
         " angles";
}

double estimateFigureBytes(const Scene& scene) {
  constexpr double kFixed = 300e6;          // VTK, Mesa's llvmpipe and their caches, measured
  constexpr double kPerSample = 96;         // six sampled fields, and their vtkImageData copy
  constexpr double kPerSurfacePoint = 220;  // points, normals, colours, quads, GPU copies:
                                            // measured, fig05 at 0.5° (721²) peaks at 616 MiB
  constexpr double kPerPixel = 50;          // 4× multisampled colour and depth, resolve, read-back
  double surfaces = 0;
  for (const Panel& panel : scene.panels)
    if (panel.kind == PanelKind::Surface) surfaces += static_cast<double>(panel.fields.size());
  const double samples = static_cast<double>(scene.plane.uCount()) * scene.plane.vCount();
  const double pixels = static_cast<double>(scene.size[0]) * scene.size[1];
  return kFixed + samples * (kPerSample + kPerSurfacePoint * surfaces) + pixels * kPerPixel;
}

Figure computeFigure(const Scene& scene) {
  Figure fig;
  fig.sampled = samplePlane(scene.manipulator, *scene.convention, scene.plane);
  fig.fields = toImageData(fig.sampled);

  // Every curve the figure draws: the levels of contour panels, and the zero level of each
  // determinant surface.
  std::vector<std::pair<Field, std::vector<double>>> wanted;
  const auto want = [&](Field f, double level) {
    for (auto& [field, levels] : wanted)
      if (field == f) {
        if (std::find(levels.begin(), levels.end(), level) == levels.end()) levels.push_back(level);
        return;
      }
    wanted.push_back({f, {level}});
  };
  for (const Panel& panel : scene.panels) {
    if (panel.kind == PanelKind::Contour)
      for (double level : panel.levels) want(panel.fields[0], level);
    else if (panel.fields.size() == 1 && describe(panel.fields[0]).signedAboutZero)
      want(panel.fields[0], 0.0);
  }
  vtkNew<vtkAppendPolyData> append;
  for (const auto& [field, levels] : wanted) {
    append->AddInputData(
        levelCurves(fig.sampled, fig.fields, scene.manipulator, *scene.convention, field, levels));
  }
  if (wanted.empty()) {
    fig.curves =
        levelCurves(fig.sampled, fig.fields, scene.manipulator, *scene.convention, Field::DetD, {});
  } else {
    append->Update();
    fig.curves = append->GetOutput();
  }
  return fig;
}

void renderFigure(const Scene& scene, Figure& fig, OffscreenWindow& window) {
  const int width = scene.size[0], height = scene.size[1];
  window.clear();
  window.resize(width, height);
  vtkRenderWindow* w = window.window();

  // The title band on top, then the panels stacked by their height shares.
  const double titleBand = std::min(0.08, 70.0 / height);
  vtkNew<vtkRenderer> titleRenderer;
  titleRenderer->SetViewport(0, 1 - titleBand, 1, 1);
  titleRenderer->SetBackground(1, 1, 1);
  const std::string title = scene.title.empty() ? defaultTitle(scene) : scene.title;
  titleRenderer->AddActor2D(screenText(title, 20, 0.5, 0.5, VTK_TEXT_CENTERED, true));
  w->AddRenderer(titleRenderer);

  double total = 0;
  for (const Panel& panel : scene.panels) total += panel.height;
  double top = 1 - titleBand;
  for (const Panel& panel : scene.panels) {
    const double share = (1 - titleBand) * panel.height / total;
    vtkNew<vtkRenderer> r;
    r->SetViewport(0, top - share, 1, top);
    r->SetBackground(1, 1, 1);
    w->AddRenderer(r);
    if (panel.kind == PanelKind::Surface)
      surfacePanel(r, panel, fig, scene.colourMap);
    else
      contourPanel(r, panel, fig, width / (share * height));
    top -= share;
  }
  fig.image = window.render();
}

}  // namespace loci
