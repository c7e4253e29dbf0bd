/// @file figure.cpp
/// @brief The figure pipeline: sample the domain, contour and refine every curve the panels ask
/// for, then lay the panels out under a title band and let each kind draw its own.
#include "render/figure.hpp"

#include "fields/touch_curves.hpp"
#include "fields/touch_zeros.hpp"
#include "figure/statements.hpp"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "figure/layout.hpp"
#include "figure/markup.hpp"
#include "figure/panel_kind.hpp"
#include "figure/provenance.hpp"
#include "figure/titles.hpp"
#include "kinematics/singularity.hpp"
#include "render/level_surface.hpp"
#include "render/offscreen_window.hpp"
#include "render/panel_canvas.hpp"
#include "render/png_image.hpp"
#include "render/text.hpp"

namespace loci {

namespace {

/// The fields a volume is sampled for: det D_ω and the lengths always (--data's .vti holds
/// them), and what the panels draw.
std::vector<Field> volumeFields(const Scene& scene) {
  std::vector<Field> fields{Field::DetDOmega};
  for (Field f : {Field::L1, Field::L2, Field::L3})
    if (hasField(*scene.mechanism, f)) fields.push_back(f);
  // A working mode's reach: det C (not a number out of it) and its margin. (The lengths only
  // where the actuators are lengths.)
  if (hasField(*scene.mechanism, Field::Reach))
    fields.insert(fields.end(), {Field::DetC, Field::Reach});
  if (!scene.paperFamily()) {
    // Every leg, and the normalised determinant, by which a design singular everywhere is said.
    fields.push_back(Field::DetDOmegaNormalised);
    for (Field f : {Field::L4, Field::L5, Field::L6})
      if (hasField(*scene.mechanism, f)) fields.push_back(f);
  }
  for (const Panel& panel : scene.panels)
    for (Field f : panel.fields)
      if (std::find(fields.begin(), fields.end(), f) == fields.end()) fields.push_back(f);
  return fields;
}

}  // namespace

double estimateFigureBytes(const Scene& scene, bool vectors) {
  constexpr double kFixed = 300e6;  // VTK, Mesa's llvmpipe and their caches, measured
  constexpr double kPerValue = 16;  // a plane's sampled value, as calibrated when the image
                                    // data copied it (8 since: the estimate errs high)
  constexpr double kPerPixel = 50;  // 4× multisampled colour and depth, resolve, read-back
  const double samples =
      static_cast<double>(std::visit([](const auto& d) { return d.size(); }, scene.domain));
  const double pixels = static_cast<double>(scene.size[0]) * scene.size[1];
  // A volume's fields are read in place, and marching cubes keeps a few bytes a sample.
  const double perSample =
      std::holds_alternative<Plane>(scene.domain)
          ? kPerValue * static_cast<double>(sampledFieldCount(*scene.mechanism))
          : 8.0 * static_cast<double>(volumeFields(scene).size()) + 8;
  double bytes = kFixed + samples * perSample + pixels * kPerPixel;
  for (const Panel& panel : scene.panels)
    bytes += panel.kind->estimateBytes(panel, samples, pixels);
  // PDF and SVG of a figure with 3D panels: its scenes drawn again at 300 dpi (framebuffers,
  // read-back), then the picture and its crops.
  const bool pictures = std::any_of(scene.panels.begin(), scene.panels.end(),
                                    [](const Panel& p) { return p.kind->drawsAPicture(); });
  if (const int factor = rasterScaleFor(figureScale(scene)); vectors && pictures && factor > 1)
    bytes += pixels * factor * factor * (kPerPixel + 6);
  return bytes;
}

namespace {

/// Moves the level surfaces' points to the actuator lengths of their poses (their `lengths`
/// array, mm), keeping the coordinates (degrees) as the point array `coordinates`; gives each
/// point the surface's normal in joint space (`normal`, towards the side where the two assembly
/// modes that meet there exist) and turns each triangle's front to that side.
void placeAtLengths(vtkPolyData* surfaces, const Manipulator& m) {
  vtkPoints* points = surfaces->GetPoints();
  vtkDataArray* lengths = surfaces->GetPointData()->GetArray("lengths");
  if (points == nullptr || lengths == nullptr) return;  // nothing drawn
  const vtkIdType n = points->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> coordinates, normals;
  coordinates->SetName("coordinates");
  normals->SetName("normal");
  for (vtkDoubleArray* a : {coordinates.Get(), normals.Get()}) {
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(n);
  }
  vtkNew<vtkPoints> atLengths;
  atLengths->SetDataTypeToDouble();
  atLengths->SetNumberOfPoints(n);
  for (vtkIdType k = 0; k < n; ++k) {
    coordinates->SetTuple(k, points->GetPoint(k));
    atLengths->SetPoint(k, lengths->GetTuple3(k));
  }
  vtkDataArray* quaternions = surfaces->GetPointData()->GetArray("quaternion");
  inParallel(static_cast<int>(n), [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      double w[4];
      quaternions->GetTuple(k, w);
      const Mat3 rotation = Eigen::Quaterniond(w[0], w[1], w[2], w[3]).toRotationMatrix();
      normals->SetTypedTuple(k, singularLengthsNormal(m, rotation).data());
    }
  });
  surfaces->SetPoints(atLengths);
  surfaces->GetPointData()->AddArray(coordinates);
  surfaces->GetPointData()->AddArray(normals);
  turnTriangles(surfaces, normals);
}

}  // namespace

Figure computeFigure(const Scene& scene) {
  Figure fig;
  if (const Plane* plane = std::get_if<Plane>(&scene.domain)) {
    fig.sampled = samplePlane(*scene.mechanism, *scene.parametrisation, *plane);
    fig.fields = toImageData(fig.plane());
  } else {
    const std::vector<Field> fields = volumeFields(scene);
    fig.sampled = sampleVolume(*scene.mechanism, *scene.parametrisation,
                               std::get<Volume>(scene.domain), fields);
    fig.fields = toImageData(fig.volume());
  }

  // Every curve the panels draw, grouped by field in the order first asked for.
  std::vector<std::pair<Field, std::vector<double>>> wanted;
  for (const Panel& panel : scene.panels)
    for (const CurveRequest& request : panel.kind->curves(panel)) {
      auto it = std::find_if(wanted.begin(), wanted.end(),
                             [&](const auto& w) { return w.first == request.field; });
      if (it == wanted.end()) it = wanted.insert(wanted.end(), {request.field, {}});
      if (std::find(it->second.begin(), it->second.end(), request.level) == it->second.end())
        it->second.push_back(request.level);
    }
  // A family with working modes: its type I loci (the boundary of their reach, det C = 0) are
  // drawn with its type II loci; over a volume, as the surface reach = 0.
  if (hasField(*scene.mechanism, Field::Reach) &&
      std::holds_alternative<SampledVolume>(fig.sampled) && !wanted.empty())
    wanted.push_back({Field::Reach, {0.0}});
  if (hasField(*scene.mechanism, Field::Reach) &&
      std::holds_alternative<SampledPlane>(fig.sampled)) {
    const bool loci = std::any_of(wanted.begin(), wanted.end(), [](const auto& w) {
      return w.first != Field::DetC && w.first != Field::Reach && w.first != Field::DetE &&
             describe(w.first).signedAboutZero &&
             std::find(w.second.begin(), w.second.end(), 0.0) != w.second.end();
    });
    auto detC = std::find_if(wanted.begin(), wanted.end(),
                             [](const auto& w) { return w.first == Field::DetC; });
    if (loci && detC == wanted.end())
      wanted.push_back({Field::DetC, {0.0}});
    else if (loci && std::find(detC->second.begin(), detC->second.end(), 0.0) == detC->second.end())
      detC->second.push_back(0.0);
  }
  if (std::holds_alternative<SampledPlane>(fig.sampled)) {
    vtkNew<vtkAppendPolyData> append;
    for (const auto& [field, levels] : wanted)
      append->AddInputData(levelCurves(fig.plane(), fig.fields, *scene.mechanism,
                                       *scene.parametrisation, field, levels));
    // The zeros without a sign change of every determinant whose loci are drawn (of each of
    // det D's factors): vertices, before the curves.
    for (const auto& [field, levels] : wanted) {
      const FieldDescriptor& d = describe(field);
      if (!d.signedAboutZero || std::find(levels.begin(), levels.end(), 0.0) == levels.end())
        continue;
      std::vector<Field> factors =
          d.zeroSetFactors ? std::vector<Field>{(*d.zeroSetFactors)[0], (*d.zeroSetFactors)[1]}
                           : std::vector<Field>{field};
      if (field == Field::DetC && hasField(*scene.mechanism, Field::Reach))
        factors = {Field::Reach};  // as levelCurves traces it
      for (Field factor : factors) {
        if (isZeroEverywhere(factor, fig.plane(), *scene.mechanism)) continue;
        TouchZeros found{field, factor, {}, {}, {}};
        TouchZeroReport report;
        std::vector<Vec2> points =
            touchZeros(fig.plane(), factor, *scene.mechanism, *scene.parametrisation, &report);
        found.certificate = certifyTouchZeros(fig.plane(), factor, *scene.mechanism,
                                              *scene.parametrisation, points, report.tolerance);
        const Plane& plane = fig.plane().plane;
        const auto magnitude = [&](const Vec2& uv) {
          const std::array<double, kMaxDof> q = plane.coordinates(uv[0], uv[1]);
          return std::abs(evaluateField(factor, *scene.mechanism, *scene.parametrisation,
                                        std::span<const double>(q.data(), plane.coordinateCount)));
        };
        for (std::vector<Vec2>& chain : touchChains(points, plane, magnitude, report.tolerance)) {
          if (chain.size() >= 3)
            found.curves.push_back(std::move(chain));
          else
            found.points.insert(found.points.end(), chain.begin(), chain.end());
        }
        if (!found.points.empty() || !found.curves.empty())
          append->AddInputData(touchPoints(fig.plane(), *scene.mechanism, *scene.parametrisation,
                                           field, found.points, found.curves));
        fig.touches.push_back(std::move(found));
      }
    }
    if (wanted.empty()) {
      fig.curves = levelCurves(fig.plane(), fig.fields, *scene.mechanism, *scene.parametrisation,
                               Field::DetD, {});
    } else {
      append->Update();
      fig.curves = append->GetOutput();
    }
  } else {
    vtkNew<vtkAppendPolyData> append;
    std::vector<vtkSmartPointer<vtkPolyData>> parts;
    for (const auto& [field, levels] : wanted) {
      if (field != Field::DetDOmega && field != Field::Reach)
        throw std::logic_error("level surfaces are of det D_ω and reach; a panel kind asked for " +
                               std::string(fieldName(field)));
      for (double level : levels) {
        LevelSurfaceReport report;
        parts.push_back(levelSurface(fig.volume(), *scene.mechanism, *scene.parametrisation, level,
                                     &report, field));
        const std::string name = fieldName(field) == std::string_view("reach")
                                     ? "reach"
                                     : fieldLabel(field, *scene.mechanism);
        if (report.onReachBoundary > 0 && report.maxAbs > 0) {
          char note[240];
          std::snprintf(note, sizeof note,
                        "%d vertices of %s = %g lie where it meets the boundary of reach, on "
                        "that boundary; %d of them moved along it onto the surface",
                        report.onReachBoundary, plainText(name).c_str(), level,
                        report.settledOnBoundary);
          fig.notes.push_back(note);
        }
        if (report.leftOut > 0) {
          char note[240];
          std::snprintf(note, sizeof note,
                        "%d vertices of %s = %g on or near the boundary of reach did not reach "
                        "it: their triangles are left out",
                        report.leftOut, plainText(name).c_str(), level);
          fig.notes.push_back(note);
        }
        if (report.unconverged > 0 && report.tolerance > 0) {  // met in no test or scene
          char note[240];
          std::snprintf(note, sizeof note,
                        "%d vertices of %s = %g stop short of the refinement's tolerance: "
                        "|%s| up to %.2g of its largest value",
                        report.unconverged, plainText(name).c_str(), level, plainText(name).c_str(),
                        report.worstResidual / report.maxAbs);
          fig.notes.push_back(note);
        }
      }
    }
    // The zeros without a sign change of det D_ω and of the reach, as curves and points.
    for (const auto& [field, levels] : wanted) {
      if (std::find(levels.begin(), levels.end(), 0.0) == levels.end()) continue;
      if (zeroEverywhereStatement(field, fig.volume(), *scene.mechanism)) continue;
      VolumeTouches found{field, {}, {}, {}};
      found.found = touchCurves(fig.volume(), field, *scene.mechanism, *scene.parametrisation, 1e-5,
                                &found.report);
      // That there are no others, or where that is not proved (points it finds are added).
      found.certificate = certifyTouchCurves(fig.volume(), field, *scene.mechanism,
                                             *scene.parametrisation, found.found);
      if (!found.found.curves.empty() || !found.found.points.empty())
        parts.push_back(touchCurvesData(found.found, field, fig.volume().volume, *scene.mechanism,
                                        *scene.parametrisation));
      fig.volumeTouches.push_back(std::move(found));
    }
    // Where there are such zeros, which cells are they (representation 2, as over a plane) and
    // which the surfaces (0).
    const bool touched = std::any_of(
        fig.volumeTouches.begin(), fig.volumeTouches.end(),
        [](const auto& t) { return !t.found.curves.empty() || !t.found.points.empty(); });
    for (const vtkSmartPointer<vtkPolyData>& part : parts) {
      if (touched) {
        vtkNew<vtkIntArray> representation;
        representation->SetName("representation");
        representation->SetNumberOfValues(part->GetNumberOfCells());
        representation->FillValue(part->GetNumberOfPolys() > 0 ? 0 : kTouchRepresentation);
        part->GetCellData()->AddArray(representation);
      }
      append->AddInputData(part);
    }
    fig.curves = vtkSmartPointer<vtkPolyData>::New();
    if (!parts.empty()) {
      append->Update();
      fig.curves = append->GetOutput();
    }
  }

  // Level surfaces drawn in joint space: at the actuator lengths of their poses.
  if (!scene.panels.empty() &&
      scene.panels[0].kind->levelSetSpace(scene.panels[0]) == LevelSetSpace::Lengths)
    placeAtLengths(fig.curves, scene.manipulator);

  // What the panels must say in words, for stderr as well.
  for (std::size_t k = 0; k < scene.panels.size(); ++k)
    for (const std::string& s : scene.panels[k].kind->statements(scene.panels[k], scene, fig))
      fig.notes.push_back("panels[" + std::to_string(k) + "]: " + plainText(s));
  return fig;
}

namespace {

/// Draws the title band and the panels into `window` (cleared first), with `notes`.
void drawPanels(const Scene& scene, const Figure& fig, OffscreenWindow& window,
                const FigureStyle& style, DrawingNotes& notes, std::string* titleText) {
  const double width = scene.size[0], height = scene.size[1];
  window.clear();
  window.resize(scene.size[0], scene.size[1]);
  vtkRenderWindow* w = window.window();
  // The title band on top, as high as its lines, then the panels.
  const TextStyle titleStyle{style.titleFont(), true};
  const std::string title = wrapText(scene.title.empty() ? defaultTitle(scene) : scene.title,
                                     titleStyle, width - 8 * style.gap());
  if (titleText) *titleText = plainText(title);
  const double band = measureText(title, titleStyle)[1] + 5 * style.gap();
  vtkNew<vtkRenderer> titleRenderer;
  titleRenderer->SetViewport(0, 1 - band / height, 1, 1);
  titleRenderer->SetBackground(1, 1, 1);
  addText(titleRenderer, title, titleStyle, Anchor::inViewport(0.5, 0.5), VTK_TEXT_CENTERED,
          VTK_TEXT_CENTERED);
  w->AddRenderer(titleRenderer);

  // The panels in a grid of one to three columns (figure/layout.hpp), row by row.
  const std::vector<std::array<double, 4>> cells = panelCells(scene, band);
  for (std::size_t k = 0; k < scene.panels.size(); ++k) {
    const std::size_t before = notes.said.size();
    PanelCanvas canvas(w, cells[k], width, height, style, notes);
    scene.panels[k].kind->draw(canvas, scene.panels[k], scene, fig);
    for (std::size_t n = before; n < notes.said.size(); ++n)
      notes.said[n] = "panels[" + std::to_string(k) + "]: " + notes.said[n];
  }
}

/// Draws the figure's panels into `window` and renders it; returns what the vector writers
/// need to know of the drawing.
DrawingNotes drawFigure(const Scene& scene, Figure& fig, OffscreenWindow& window,
                        std::string* titleText = nullptr) {
  const FigureStyle style{figureScale(scene)};
  DrawingNotes notes;
  // Drawn again, once, when axes over one range chose different tick steps (SharedTicks).
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      if (!notes.ticks.differ()) break;
      SharedTicks ticks = notes.ticks;
      ticks.impose();
      notes = DrawingNotes{};
      notes.ticks = ticks;
    }
    drawPanels(scene, fig, window, style, notes, titleText);
  }
  fig.image = window.render();
  return notes;
}

}  // namespace

void renderFigure(const Scene& scene, Figure& fig, OffscreenWindow& window, bool vectors) {
  std::string title;
  const DrawingNotes notes = drawFigure(scene, fig, window, &title);
  fig.notes.insert(fig.notes.end(), notes.said.begin(), notes.said.end());
  if (!vectors) return;
  VectorPage page = captureVectorPage(window.window(), notes);
  const double scale = figureScale(scene);
  page.pixelsPerInch = pagePixelsPerInch(scale);
  page.title = std::string(title);
  std::replace(page.title.begin(), page.title.end(), '\n', ' ');
  page.provenance = provenanceOf(scene);
  if (!notes.scenes.empty()) {
    // The 3D scenes' pictures: from the PNG when it has 300 dpi, else from the same scenes
    // drawn again at as many times the pixels, as far as the largest drawing allows.
    const int wanted = rasterScaleFor(scale);
    const int factor =
        std::max(1, std::min(wanted, kLargestDrawing / std::max(scene.size[0], scene.size[1])));
    if (factor < wanted) {
      char note[240];
      std::snprintf(note, sizeof note,
                    "the 3D panels' pictures in PDF and SVG have %.0f dpi, not 300: %d times "
                    "the figure's %d x %d pixels would be beyond the largest drawing, %d pixels "
                    "a side",
                    factor * page.pixelsPerInch, wanted, scene.size[0], scene.size[1],
                    kLargestDrawing);
      fig.notes.push_back(note);
    }
    fillPictures(page,
                 factor == 1 ? toRgbImage(fig.image) : drawScenesLarger(window, notes, factor),
                 factor);
  }
  fig.page = std::move(page);
}

}  // namespace loci
