/// @file surface_panel.cpp
/// @brief The `surface` panel kind: fields as surfaces over the plane in one 3D plot — one
/// signed field (a determinant) colour-mapped about zero with its zero level drawn on it, or one
/// to three lengths, one colour each on a shared axis, with a legend.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkColorSeries.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "figure/panel_declarations.hpp"
#include "figure/statements.hpp"
#include "figure/ticks.hpp"
#include "figure/titles.hpp"
#include "render/axes_box.hpp"
#include "render/colour_bar.hpp"
#include "render/draining_mapper.hpp"
#include "render/drawing.hpp"
#include "render/figure.hpp"
#include "render/panel_canvas.hpp"
#include "render/surface_mesh.hpp"
#include "render/text.hpp"

namespace loci {
namespace {

constexpr double kElevationDeg = 28;  // the camera's, above the plane
constexpr double kAzimuthDeg = 37.5;  // about z, from −v towards +u

/// The unit vector from the plot's centre towards the camera, (+u, −v, +z).
Vec3 viewOf3D() {
  const double az = radians(kAzimuthDeg), el = radians(kElevationDeg);
  return Vec3(std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el));
}

constexpr double kMaxLiftPixels = 4;  // how far a curve's vertex may be moved towards the eye

/// Gives level curves of `f` in plane coordinates (u, v, value) points of their own in world
/// coordinates, each vertex moved towards `eye` along its own line of sight until it clears a
/// drawn mesh that lies `sag` world units above the exact surface there, and a pixel more: by
/// (sag + a pixel) / (r · n), r the unit line of sight and n = (−∂z/∂x, −∂z/∂y, 1) the surface's
/// upward normal from the field's analytic gradient, and at most kMaxLiftPixels pixels (where
/// the surface is seen edge-on); not at all where it faces away (where the surface in front
/// usually hides it). Nothing moves on the picture. The points they had, which the figure's
/// data share, are left as they are.
void towardsEye(vtkPolyData* curves, const Scene& scene, Field f, const Plane& p,
                const SurfaceWorld& world, const Vec3& eye, double sag, double worldPerPixel) {
  vtkPoints* planePoints = curves->GetPoints();
  if (planePoints == nullptr) return;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(planePoints->GetNumberOfPoints());
  const double most = kMaxLiftPixels * worldPerPixel;
  for (vtkIdType k = 0; k < planePoints->GetNumberOfPoints(); ++k) {
    double q[3];
    planePoints->GetPoint(k, q);
    const Vec3 at = world.at(q[0], q[1], q[2]);
    const Eigen::Vector2d gradient =
        planeValueAndGradient(f, *scene.mechanism, *scene.parametrisation, p, q[0], q[1]).gradient;
    const Vec3 normal(-world.scale * gradient[0] / world.su, -world.scale * gradient[1] / world.sv,
                      1.0);
    const Vec3 sight = (eye - at).normalized();
    const double facing = sight.dot(normal);
    // A vertex where the surface faces away is (but for the plot's open sides) hidden by the
    // surface in front of it: left there.
    const double distance = facing <= 0                           ? 0.0
                            : facing * most > sag + worldPerPixel ? (sag + worldPerPixel) / facing
                                                                  : most;
    const Vec3 moved = at + distance * sight;
    points->SetPoint(k, moved.data());
  }
  curves->SetPoints(points);
}

/// The widest a 3D plot is drawn, over its height: its box and labels fill about that.
constexpr double kWidest = 1.4;
/// The width of a 3D plot over its height below which it is drawn no taller.
constexpr double kTallest = 1.1;

/// The scene's `mesh`, or 0.
int fixedVertices(const Panel& panel) {
  return static_cast<int>(panel.number("mesh", 0));
}

/// About how many world units a pixel of a 3D plot in a `width` × `height` viewport spans, a
/// first estimate before the camera is framed (for the z axis's tick step and the range the
/// surface spans): the box's side taken as 0.46 of the smaller dimension. Framed to fill its
/// room (fitCameraToAxesBox), it fills 0.54 to 0.69 of it in the figures measured, and the
/// display mesh is made for the camera's own scale (worldPerPixelAtFocus).
double worldPerPixelOf(double width, double height) {
  return kPlotSide / (0.46 * std::min(width, height));
}

/// The z axis's ticks, over [lo, hi] in label units, for a z axis `worldHeight` world units
/// high: as many as its labels leave room for, stacked (the colour bar shares them).
AxisTicks zAxisTicks(double lo, double hi, double worldHeight, double worldPerPixel,
                     const FigureStyle& style) {
  const double labelHeight = measureText("0", TextStyle{style.labelFont()})[1];
  return chooseTicks(
      lo, hi, 0.88 * worldHeight / worldPerPixel, false,
      [&](const std::string&) { return labelHeight; }, 0.5 * labelHeight);
}

/// The plot's box (the surface's plane and its z axis over [zLo, zHi] in label units, its
/// ticks `zTicks`, shared with a colour bar if there is one), for the camera of cameraFor3D.
AxesBox axesOf(const Plane& p, const std::vector<Quantity>& coordinates, const SurfaceWorld& world,
               const AxisTicks& zTicks, double zLo, double zHi) {
  AxesBox axes;
  axes.axes[0] = {p.uRange,
                  coordinateAxisLabel(coordinates, p.uAxis()),
                  coordinates[p.uAxis()].unit == Unit::Degree,
                  {}};
  axes.axes[1] = {p.vRange,
                  coordinateAxisLabel(coordinates, p.vAxis()),
                  coordinates[p.vAxis()].unit == Unit::Degree,
                  {}};
  // The z axis's title is drawn in the plot's top left corner (addZTitle).
  axes.axes[2] = {{zLo, zHi}, "", false, zTicks};
  axes.world = [world](const Vec3& x) { return world.at(x[0], x[1], x[2] * world.unit); };
  axes.view = viewOf3D();
  return axes;
}

/// The z axis's title in the plot's top left corner, where no label of any length is cut off.
void addZTitle(vtkRenderer* r, const SurfaceWorld& world, const FigureStyle& style) {
  addText(r, world.title, TextStyle{style.headingFont()}, Anchor::inViewport(0, 1), VTK_TEXT_LEFT,
          VTK_TEXT_TOP, 3 * style.gap(), -2 * style.gap());
}

/// Points the camera at the plot from viewOf3D and frames the box `axes` and its labels in
/// the plot's `width` × `height` viewport, below `topRoom` pixels kept for the z axis's title
/// (and any statement under it).
void cameraFor3D(vtkRenderer* r, const AxesBox& axes, const FigureStyle& style, double width,
                 double height, double topRoom) {
  const std::array<double, 6> b = axesBoxBounds(axes);
  const Vec3 centre(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
  vtkCamera* camera = r->GetActiveCamera();
  camera->SetFocalPoint(centre.data());
  const Vec3 eye = centre + 4.0 * kPlotSide * viewOf3D();
  camera->SetPosition(eye.data());
  camera->SetViewUp(0, 0, 1);
  const double gap = style.gap();
  fitCameraToAxesBox(r, axes, style, {gap, gap, width - gap, height - topRoom});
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

/// The sentences a surface panel says: a determinant that is zero everywhere, and why.
std::vector<std::string> surfaceStatements(const Panel& panel, const Scene& scene,
                                           const Figure& fig) {
  if (panel.fields.size() != 1) return {};
  if (const auto s = zeroEverywhereStatement(panel.fields[0], fig.plane(), *scene.mechanism))
    return {*s};
  return {};
}

constexpr int kColourSteps = 1024;  // smooth at any size: 1/1024 of the range a step

void drawSurfaces(PanelCanvas& canvas, const Panel& panel, const Scene& scene, const Figure& fig) {
  const FigureStyle& style = canvas.style();
  const SampledPlane& s = fig.plane();
  const Plane& p = s.plane;
  const Parametrisation& c = *scene.parametrisation;
  const double W = canvas.width(), H = canvas.height(), gap = style.gap();
  const TextStyle label{style.labelFont()}, heading{style.headingFont()};
  SurfaceWorld world = surfaceWorldOf(p);
  // White under the whole panel: the plot and its key may leave parts of it uncovered.
  canvas.addRenderer(0, 0, W, H);

  if (panel.fields.size() == 1 && describe(panel.fields[0]).signedAboutZero) {
    // A determinant: symmetric diverging colours about zero, the zero level on the surface.
    const Field f = panel.fields[0];
    // A field zero everywhere (its statement says why) is drawn flat at zero: its samples are
    // rounding, whose pattern would mean nothing.
    const std::vector<std::string> said = surfaceStatements(panel, scene, fig);
    const bool flat = !said.empty();
    // The largest magnitude over the samples and between them, where the surface is drawn.
    const std::array<double, 2> range =
        drawnRange(s, *scene.mechanism, c, panel.fields, startingVertices(worldPerPixelOf(W, H)));
    double maxAbs = flat ? 0.0 : std::max(-range[0], range[1]);
    if (!(maxAbs > 1e-300)) maxAbs = 1;
    // A power of ten in the unit only for values far from 1 (mm⁶ determinants).
    const int exponent =
        maxAbs >= 1e-2 && maxAbs < 1e3 ? 0 : static_cast<int>(std::floor(std::log10(maxAbs)));
    world.unit = std::pow(10.0, exponent);
    world.scale = 0.32 * kPlotSide / maxAbs;
    // The unit of the labels: ×10^k mm⁶ (det E and the normalised determinant are numbers).
    std::string unit = exponent == 0 ? "" : "×10^{" + formatNumber(exponent) + "}";
    const std::string fieldUnitText = fieldUnit(f, *scene.mechanism),
                      fieldText = fieldLabel(f, *scene.mechanism);
    if (!fieldUnitText.empty()) unit += (unit.empty() ? "" : " ") + fieldUnitText;
    world.title = fieldText + (unit.empty() ? "" : " (" + unit + ")");
    // Ticks for the plot's estimated size (its width less a column of about 15 %), and the
    // range out to the next tick, so that the box and the colour bar end on a labelled value.
    const double m = maxAbs / world.unit;  // in label units
    const double step = zAxisTicks(-m, m, 0.64 * kPlotSide,
                                   worldPerPixelOf(std::min(0.85 * W, kWidest * H), H), style)
                            .step;
    const double top = std::ceil(m / step - 1e-9) * step;
    // A flat surface has one value: its z axis says 0, and it has no colour bar, whose range
    // would be made up.
    const AxisTicks zTicks = flat ? AxisTicks{top, {0.0}, {"0"}} : ticksWithStep(-top, top, step);

    // The colour bar's column, then the 3D plot beside it.
    const std::string barTitle = fieldText + (unit.empty() ? "" : "\n" + unit);
    double labelWidth = 0;
    for (const std::string& t : zTicks.labels)
      labelWidth = std::max(labelWidth, measureText(t, label)[0]);
    const double barWidth = 22 * style.scale;
    const double column =
        flat ? 0.0
             : std::max(measureText(barTitle, heading)[0], barWidth + 2 * gap + labelWidth) +
                   6 * gap;
    // The colour bar beside the plot, in a column; or, in a panel taller than wide where the
    // plot is the wider for it (by 15 %), under the plot, in a band: the bar across, its title
    // at its left, its labels under it.
    const double labelHeight = measureText("0", label)[1];
    const double titleSize = measureText(barTitle, heading)[1];
    const double band = 4 * gap + std::max(titleSize, barWidth + gap + labelHeight);
    const double besideWidth = std::min(W - column, kWidest * H);
    const double underWidth = std::min(W, kWidest * (H - band));
    const bool under = !flat && H > W && underWidth > 1.15 * besideWidth &&
                       0.55 * W > measureText(barTitle, heading)[0] + 20 * gap;
    // The plot no wider than its picture needs, the bar beside or under it, the two centred.
    // In a panel taller than that, no taller than the picture needs either, centred.
    const double plotWidth = under ? underWidth : besideWidth;
    const double px = under ? 0.5 * (W - plotWidth) : 0.5 * (W - column - plotWidth);
    const double plotHeight = std::min(under ? H - band : H, plotWidth / kTallest);
    const double py = under ? band + 0.5 * (H - band - plotHeight) : 0.5 * (H - plotHeight);
    vtkRenderer* r = canvas.addSceneRenderer(px, py, px + plotWidth, py + plotHeight);

    // The statements, under the z axis's title; the box below both.
    std::string text;
    for (const std::string& line : said)
      text += (text.empty() ? "" : "\n") + wrapText(line, label, plotWidth - 8 * gap);
    const double titleRoom = 3 * gap + measureText("0", heading)[1];
    const double topRoom = titleRoom + (text.empty() ? 0.0 : measureText(text, label)[1] + gap);
    const AxesBox axes = axesOf(p, scene.coordinates(), world, zTicks, -top, top);
    cameraFor3D(r, axes, style, plotWidth, plotHeight, topRoom);
    const double worldPerPixel = worldPerPixelAtFocus(r);

    vtkSmartPointer<vtkColorTransferFunction> colours =
        divergingColours(scene.colourMap, -top, top);
    vtkNew<vtkLookupTable> table;
    table->SetNumberOfTableValues(kColourSteps);
    table->SetRange(-top, top);
    for (int k = 0; k < kColourSteps; ++k) {
      double rgb[3];
      colours->GetColor(-top + 2 * top * k / (kColourSteps - 1.0), rgb);
      table->SetTableValue(k, rgb[0], rgb[1], rgb[2], 1.0);
    }

    const int flatVertices = p.discRadiusDeg > 0 ? 121 : 2;  // a disc's edge cut smoothly
    const DisplayGrid display =
        flat ? DisplayGrid{displayPlane(p, flatVertices, flatVertices), 0.0, {}}
             : displayGrid(*scene.mechanism, c, panel.fields, p, world, worldPerPixel,
                           fixedVertices(panel));
    vtkNew<DrainingPolyDataMapper> mapper;
    mapper->SetInputData(surfaceData(*scene.mechanism, c, f, display.plane, world,
                                     flat ? std::span<const unsigned char>() : display.diagonals[0],
                                     flat));
    mapper->SetLookupTable(table);
    mapper->SetScalarRange(-top, top);
    mapper->SetInterpolateScalarsBeforeMapping(true);
    mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(2, 2);
    vtkNew<vtkActor> surface;
    surface->SetMapper(mapper);
    surface->GetProperty()->SetAmbient(0.35);
    surface->GetProperty()->SetDiffuse(0.65);
    surface->GetProperty()->SetSpecular(0.05);
    r->AddActor(surface);

    addAxesBox(r, axes, style, &canvas.ticks());
    addZTitle(r, world, style);
    if (!text.empty())
      addText(r, text, TextStyle{style.labelFont(), false, kBlack}, Anchor::inViewport(0.5, 1),
              VTK_TEXT_CENTERED, VTK_TEXT_TOP, 0, -titleRoom);
    if (flat) return;  // no zero level to draw on it: the surface is the zero level

    // The zero level on the surface (z = 0 there), as in the contour panel, thinned to vertices
    // about 1.5 pixels apart (in the plot's u degrees). Its vertices lie on the exact surface,
    // which the display mesh's flat cells cut below or above between their vertices: each is
    // moved towards the eye along its line of sight until it clears them (towardsEye).
    const vtkSmartPointer<vtkPolyData> zero = thinnedForDrawing(
        selectCurves(fig.curves, f, 0.0), 1.5 * worldPerPixel / world.su, world.sv / world.su);
    const double* eye = r->GetActiveCamera()->GetPosition();
    towardsEye(zero, scene, f, p, world, Vec3(eye[0], eye[1], eye[2]), display.sag, worldPerPixel);
    r->AddActor(curveActor(zero, kBlack, style.line()));

    // The colour bar: a strip of vertex colours (smooth at any size), ticks and labels.
    if (under) {
      vtkRenderer* bar = canvas.addRenderer(0, py - band, W, py);
      // The title clear of the first label, which is centred under the bar's left end.
      const double titleWidth = measureText(barTitle, heading)[0] + 0.5 * labelWidth;
      const double length = std::min(0.55 * W, W - titleWidth - 10 * gap);
      const double x0 = 0.5 * (W - length + titleWidth + 2 * gap), x1 = x0 + length;
      const double y0 = 2 * gap + labelHeight + gap, y1 = y0 + barWidth;
      addText(bar, barTitle, heading,
              Anchor::inViewport((x0 - 2 * gap - 0.5 * labelWidth) / W, 0.5 * (y0 + y1) / band),
              VTK_TEXT_RIGHT, VTK_TEXT_CENTERED);
      addColourBar(bar, colours, -top, top, {x0, y0, x1, y1}, style, true);
      // The z axis's labels, as many as fit across (every second, third … counted from 0).
      const AxisTicks across = fittingTicks(
          -top, top, length, false, [&](const std::string& t) { return measureText(t, label)[0]; },
          2 * gap, zTicks);
      for (std::size_t n = 0; n < across.values.size(); ++n) {
        const double x = x0 + length * (across.values[n] + top) / (2 * top);
        addText(bar, across.labels[n], label, Anchor::inViewport(x / W, (y0 - gap) / band),
                VTK_TEXT_CENTERED, VTK_TEXT_TOP);
      }
      return;
    }
    vtkRenderer* bar =
        canvas.addRenderer(px + plotWidth, py, px + plotWidth + column, py + plotHeight);
    const double y1 = std::min(0.8 * plotHeight, plotHeight - 4 * gap - titleSize),
                 y0 = 0.12 * plotHeight;
    addText(bar, barTitle, heading, Anchor::inViewport(0.5, y1 / plotHeight), VTK_TEXT_CENTERED,
            VTK_TEXT_BOTTOM, 0, 2 * gap);
    const double x0 = 2 * gap, x1 = x0 + barWidth;
    addColourBar(bar, colours, -top, top, {x0, y0, x1, y1}, style);
    for (std::size_t n = 0; n < zTicks.values.size(); ++n) {
      const double y = y0 + (y1 - y0) * (zTicks.values[n] + top) / (2 * top);
      addText(bar, zTicks.labels[n], label, Anchor::inViewport((x1 + gap) / column, y / plotHeight),
              VTK_TEXT_LEFT, VTK_TEXT_CENTERED);
    }
    return;
  }

  // Lengths: one solid colour per field, a shared z axis in mm, and a legend.
  const std::array<double, 2> range =
      drawnRange(s, *scene.mechanism, c, panel.fields, startingVertices(worldPerPixelOf(W, H)));
  double lo = range[0], hi = range[1];
  if (!(hi - lo > 1e-9 * std::max(1.0, std::abs(hi)))) {  // a constant length: a range about it
    lo -= 1;
    hi += 1;
  }
  const double step = niceStep(hi - lo, 6);
  lo = std::floor(lo / step) * step;
  hi = std::ceil(hi / step) * step;
  world.offset = lo;
  world.scale = 0.6 * kPlotSide / (hi - lo);
  world.title = "length (mm)";
  const double swatch = 0.8 * measureText("0", heading)[1];
  double entryWidth = 0;
  std::vector<std::string> entries;
  for (Field f : panel.fields) {
    entries.push_back(fieldLabel(f, *scene.mechanism) + " (" + fieldUnit(f, *scene.mechanism) +
                      ")");
    entryWidth = std::max(entryWidth, measureText(entries.back(), heading)[0]);
  }
  // The legend where there is room: a column beside the plot, or, in a panel taller than the
  // plot would be wide beside it, a row above the plot when the entries fit across.
  const double column = swatch + gap + entryWidth + 5 * gap;
  double rowWidth = 2 * gap;
  for (const std::string& e : entries)
    rowWidth += swatch + gap + measureText(e, heading)[0] + 4 * gap;
  const bool inRow = W - column < 0.9 * H && rowWidth <= W;
  const double band = 4 * gap + 1.6 * swatch;
  // The plot no taller than its picture needs, the row on it, the two centred.
  const double plotWidth = inRow ? W : std::min(W - column, kWidest * H);
  const double px = inRow ? 0 : 0.5 * (W - column - plotWidth);
  const double plotHeight = inRow ? std::min(H - band, plotWidth / kTallest) : H;
  const double py = inRow ? 0.5 * (H - band - plotHeight) : 0;
  vtkRenderer* r = canvas.addSceneRenderer(px, py, px + plotWidth, py + plotHeight);
  vtkRenderer* legend = inRow ? canvas.addRenderer(0, py + plotHeight, W, py + plotHeight + band)
                              : canvas.addRenderer(px + plotWidth, 0, px + plotWidth + column, H);
  const double legendWidth = inRow ? W : column, legendHeight = inRow ? band : H;
  const AxisTicks zTicks =
      zAxisTicks(lo, hi, (hi - lo) * world.scale, worldPerPixelOf(plotWidth, plotHeight), style);
  const AxesBox axes = axesOf(p, scene.coordinates(), world, zTicks, lo, hi);
  cameraFor3D(r, axes, style, plotWidth, plotHeight, 3 * gap + measureText("0", heading)[1]);
  const double worldPerPixel = worldPerPixelAtFocus(r);
  const DisplayGrid display =
      displayGrid(*scene.mechanism, c, panel.fields, p, world, worldPerPixel, fixedVertices(panel));
  double entryX = inRow ? 0.5 * (W - rowWidth) + 2 * gap : 2 * gap;
  for (std::size_t k = 0; k < panel.fields.size(); ++k) {
    const Field f = panel.fields[k];
    const double* colour = kSeriesColours[k % 3];
    vtkNew<DrainingPolyDataMapper> mapper;
    mapper->SetInputData(
        surfaceData(*scene.mechanism, c, f, display.plane, world, display.diagonals[k]));
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> surface;
    surface->SetMapper(mapper);
    surface->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    surface->GetProperty()->SetAmbient(0.3);
    surface->GetProperty()->SetDiffuse(0.7);
    r->AddActor(surface);
    // The entry: a swatch and the label, in the surface's colour, down the column or along
    // the row.
    const double y = inRow ? 0.5 * band : H - 4 * gap - (k + 0.5) * 1.6 * swatch;
    addSwatch(legend, colour, {entryX, y - 0.5 * swatch, entryX + swatch, y + 0.5 * swatch});
    addText(legend, entries[k], TextStyle{style.headingFont(), false, colour},
            Anchor::inViewport((entryX + gap + swatch) / legendWidth, y / legendHeight),
            VTK_TEXT_LEFT, VTK_TEXT_CENTERED);
    if (inRow) entryX += swatch + gap + measureText(entries[k], heading)[0] + 4 * gap;
  }
  addAxesBox(r, axes, style, &canvas.ticks());
  addZTitle(r, world, style);
}

class SurfacePanel final : public PanelKind {
 public:
  bool drawsAPicture() const override { return true; }
  const PanelDeclaration& declaration() const override { return surfaceDeclaration(); }

  std::vector<CurveRequest> curves(const Panel& panel) const override {
    if (panel.fields.size() == 1 && describe(panel.fields[0]).signedAboutZero)
      return {{panel.fields[0], 0.0}};
    return {};
  }

  // Points, normals, colours, two triangles a cell and their GPU copies, some 240 bytes a vertex
  // and surface (220 measured with quads; the triangles' ids add some 24),
  // and the grid of twice the resolution that checks the grid (every field, 8 bytes a value).
  // The grid is the scene's `mesh`, or: the plot's box, framed to fill its room, spans at most
  // about 0.55 √pixels (549 pixels a side in a 1000 × 1000 figure of one panel, less in any
  // other shape measured); 0.6 √pixels, a vertex every kPixelsPerVertex pixels of it, refined
  // to at most kRefinementBudget times that. (Referee's large.toml, 3000 × 4500 at 1° steps:
  // 1.87 GiB estimated, 1.07 GiB peak measured.)
  double estimateBytes(const Panel& panel, double, double pixels) const override {
    const double side = panel.options.contains("mesh")
                            ? panel.number("mesh", 0)
                            : std::min(0.6 * std::sqrt(pixels) / kPixelsPerVertex + 1,
                                       static_cast<double>(kMaxDisplayVertices));
    const double vertices =
        (panel.options.contains("mesh") ? 1.0 : kRefinementBudget) * side * side;
    const double checked = 4 * vertices * 8 * static_cast<double>(panel.fields.size());
    return vertices * 240 * static_cast<double>(panel.fields.size()) + checked;
  }

  std::string titlePhrase(const Panel& panel, const Mechanism& mechanism) const override {
    std::string fields;
    for (std::size_t k = 0; k < panel.fields.size(); ++k)
      fields += (k == 0                         ? ""
                 : k + 1 == panel.fields.size() ? " and "
                                                : ", ") +
                fieldLabel(panel.fields[k], mechanism);
    return fields;
  }

  std::vector<std::string> statements(const Panel& panel, const Scene& scene,
                                      const Figure& figure) const override {
    return surfaceStatements(panel, scene, figure);
  }

  void draw(PanelCanvas& canvas, const Panel& panel, const Scene& scene,
            const Figure& figure) const override {
    drawSurfaces(canvas, panel, scene, figure);
  }
};

}  // namespace

const PanelKind& surfacePanelKind() {
  static const SurfacePanel kind;
  return kind;
}

}  // namespace loci
