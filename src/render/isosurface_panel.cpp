/// @file isosurface_panel.cpp
/// @brief The `isosurface` panel kind: the singularity surface det D_ω = 0 over a volume of
/// coordinates, in a labelled 3D box, its two sides in the two colours of the colour map (the
/// side facing det D_ω > 0 warm, the other cool); or the same surface mapped to the actuator
/// lengths (L1, L2, L3) of its poses, joint space, its sides told apart by where the assembly
/// modes that meet on it exist. The camera turns by azimuth and elevation; a plane can cut the
/// surface open.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorSeries.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "fields/touch_certificate.hpp"
#include "figure/panel_declarations.hpp"
#include "figure/statements.hpp"
#include "figure/ticks.hpp"
#include "figure/titles.hpp"
#include "kinematics/inverse_position.hpp"
#include "render/axes_box.hpp"
#include "render/colour_bar.hpp"
#include "render/draining_mapper.hpp"
#include "render/drawing.hpp"
#include "render/figure.hpp"
#include "render/overlays.hpp"
#include "render/panel_canvas.hpp"
#include "render/text.hpp"

namespace loci {
namespace {

constexpr double kSide = 360;  // world units of the box's longest side

bool inLengths(const Panel& panel) {
  return panel.text("space", "coordinates") == "lengths";
}

/// The box drawn: a range per axis, its title and whether its ticks are angles; world =
/// (x − lo) · scale per axis.
struct Box {
  std::array<std::array<double, 2>, 3> range;
  std::array<double, 3> scale;
  std::array<std::string, 3> title;
  std::array<bool, 3> angles{true, true, true};
  Vec3 world(const Vec3& x) const {
    Vec3 w;
    for (int a = 0; a < 3; ++a) w[a] = (x[a] - range[a][0]) * scale[a];
    return w;
  }
  double side(int a) const { return (range[a][1] - range[a][0]) * scale[a]; }
};

/// Sides of one length per unit when the aspect is equal (the longest kSide), else a cube.
void scaleBox(Box& box, bool equalAspect) {
  double longest = 0;
  for (int a = 0; a < 3; ++a) longest = std::max(longest, box.range[a][1] - box.range[a][0]);
  for (int a = 0; a < 3; ++a)
    box.scale[a] = kSide / (equalAspect ? longest : box.range[a][1] - box.range[a][0]);
}

/// The volume's box, over its coordinates.
Box coordinateBox(const Volume& v, const std::vector<Quantity>& coordinates, bool equalAspect) {
  Box box;
  for (int a = 0; a < 3; ++a) {
    box.range[a] = v.ranges[a];
    box.title[a] = coordinateAxisLabel(coordinates, v.axes[a]);
    box.angles[a] = coordinates[v.axes[a]].unit == Unit::Degree;
  }
  // One length per unit only where the three share a unit: a mm is not a degree.
  scaleBox(box, equalAspect && box.angles[0] == box.angles[1] && box.angles[1] == box.angles[2]);
  return box;
}

/// The box of the surface's points (actuator lengths, mm), out to round numbers.
Box lengthsBox(vtkPolyData* surface, bool equalAspect) {
  Box box;
  box.angles = {false, false, false};
  double bounds[6] = {0, 1, 0, 1, 0, 1};
  if (surface->GetNumberOfPoints() > 0) surface->GetBounds(bounds);
  for (int a = 0; a < 3; ++a) {
    double lo = bounds[2 * a], hi = bounds[2 * a + 1];
    if (!(hi - lo > 1e-6)) lo -= 1, hi += 1;
    const double step = niceStep(hi - lo, 5);
    box.range[a] = {std::floor(lo / step) * step, std::ceil(hi / step) * step};
    box.title[a] = "L_{" + std::to_string(a + 1) + "} (mm)";
  }
  scaleBox(box, equalAspect);
  return box;
}

/// The unit vector from the box's centre towards the camera.
Vec3 viewDirection(double azimuthDeg, double elevationDeg) {
  const double az = radians(azimuthDeg), el = radians(elevationDeg);
  return Vec3(std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el));
}

/// The box as the axes box draws it.
AxesBox axesOf(const Box& box, const Vec3& view) {
  AxesBox axes;
  for (int a = 0; a < 3; ++a) axes.axes[a] = {box.range[a], box.title[a], box.angles[a], {}};
  axes.world = [box](const Vec3& x) { return box.world(x); };
  axes.view = view;
  return axes;
}

/// Points the camera at the box from `view` and frames it, with its labels, in whichever of
/// `regions` (pixels of the renderer) shows it the larger.
void frameCamera(vtkRenderer* r, const Box& box, const Vec3& view, const FigureStyle& style,
                 const std::vector<std::array<double, 4>>& regions) {
  const Vec3 centre(0.5 * box.side(0), 0.5 * box.side(1), 0.5 * box.side(2));
  vtkCamera* camera = r->GetActiveCamera();
  const AxesBox axes = axesOf(box, view);
  // The largest among the regions the whole fits in (or among all, if it fits in none).
  std::size_t best = 0;
  double largest = 0;
  bool bestFits = false;
  for (std::size_t k = 0; k < regions.size(); ++k) {
    camera->SetFocalPoint(centre.data());
    const Vec3 eye = centre + 4.0 * kSide * view;
    camera->SetPosition(eye.data());
    camera->SetViewUp(0, 0, 1);
    const bool fits = fitCameraToAxesBox(r, axes, style, regions[k]);
    const double pixelsPerWorld = 1 / worldPerPixelAtFocus(r);
    if ((fits && !bestFits) || (fits == bestFits && pixelsPerWorld > largest)) {
      largest = pixelsPerWorld;
      best = k;
      bestFits = fits;
    }
  }
  if (best + 1 == regions.size()) return;  // framed for it last
  camera->SetFocalPoint(centre.data());
  const Vec3 eye = centre + 4.0 * kSide * view;
  camera->SetPosition(eye.data());
  camera->SetViewUp(0, 0, 1);
  fitCameraToAxesBox(r, axes, style, regions[best]);
}

/// The two sides' colours: the colour map's ends, a little lighter, so that shading reads.
std::array<std::array<double, 3>, 2> sideColours(ColourMap map) {
  vtkNew<vtkColorTransferFunction> colours;
  if (map == ColourMap::CoolWarm) {
    colours->SetColorSpaceToDiverging();
    colours->AddRGBPoint(-1, 0.230, 0.299, 0.754);
    colours->AddRGBPoint(1, 0.706, 0.016, 0.150);
  } else {
    vtkNew<vtkColorSeries> series;
    series->SetColorScheme(vtkColorSeries::BREWER_DIVERGING_PURPLE_ORANGE_11);
    const vtkColor3ub purple = series->GetColor(series->GetNumberOfColors() - 2),
                      orange = series->GetColor(1);
    colours->AddRGBPoint(-1, purple[0] / 255.0, purple[1] / 255.0, purple[2] / 255.0);
    colours->AddRGBPoint(1, orange[0] / 255.0, orange[1] / 255.0, orange[2] / 255.0);
  }
  std::array<std::array<double, 3>, 2> sides;  // [0]: the front, positive side
  colours->GetColor(0.8, sides[0].data());
  colours->GetColor(-0.8, sides[1].data());
  return sides;
}

/// The type I surface's colour: vermillion, a little lighter, so that shading reads.
std::array<double, 3> typeIColour() {
  return {0.5 * (1 + kTypeIColour[0]), 0.5 * (1 + kTypeIColour[1]), 0.5 * (1 + kTypeIColour[2])};
}

/// The surface in world coordinates with unit normals there: the analytic gradient of det D_ω
/// carried into the box's scaling (normals transform by the inverse scaling), or the normals of
/// the surface of singular lengths.
vtkSmartPointer<vtkPolyData> worldSurface(vtkPolyData* surface, const Box& box, bool lengths,
                                          Field field = Field::DetDOmega) {
  const vtkIdType n = surface->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  vtkDataArray* direction = surface->GetPointData()->GetArray(lengths ? "normal" : "gradient");
  for (vtkIdType k = 0; k < n; ++k) {
    Vec3 x, g;
    surface->GetPoint(k, x.data());
    points->SetPoint(k, box.world(x).data());
    direction->GetTuple(k, g.data());
    for (int a = 0; a < 3; ++a) g[a] /= box.scale[a];
    const double length = g.norm();
    if (length > 0) g /= length;
    normals->SetTuple3(k, g[0], g[1], g[2]);
  }
  auto world = vtkSmartPointer<vtkPolyData>::New();
  world->SetPoints(points);
  world->GetPointData()->SetNormals(normals);
  // The triangles of `field`'s surface only (with working modes, there are the reach's too).
  vtkDataArray* fields = surface->GetCellData()->GetArray("field");
  if (!fields) {
    world->SetPolys(surface->GetPolys());
    return world;
  }
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> ids;
  const vtkIdType firstPoly = surface->GetNumberOfVerts() + surface->GetNumberOfLines();
  vtkCellArray* all = surface->GetPolys();
  vtkIdType cell = firstPoly;
  for (all->InitTraversal(); all->GetNextCell(ids); ++cell)
    if (static_cast<int>(fields->GetTuple1(cell)) == static_cast<int>(field))
      polys->InsertNextCell(ids);
  world->SetPolys(polys);
  return world;
}

/// How many triangles of `field`'s surface the figure has.
vtkIdType trianglesOf(vtkPolyData* surface, Field field) {
  vtkDataArray* fields = surface->GetCellData()->GetArray("field");
  if (!fields) return surface->GetNumberOfPolys();
  vtkIdType count = 0;
  const vtkIdType firstPoly = surface->GetNumberOfVerts() + surface->GetNumberOfLines();
  for (vtkIdType cell = firstPoly; cell < surface->GetNumberOfCells(); ++cell)
    count += static_cast<int>(fields->GetTuple1(cell)) == static_cast<int>(field);
  return count;
}

/// The zeros without a sign change of `field` that the figure found, or nullptr.
const VolumeTouches* touchesOf(const Figure& fig, Field field) {
  for (const VolumeTouches& t : fig.volumeTouches)
    if (t.field == field) return &t;
  return nullptr;
}

/// Whether every vertex and point of `a` lies within a tenth of a cell of `b`'s and the other way
/// round (the same curves found twice, as det D_ω's and the reach's are where type I and II
/// coincide; a double zero's place, the reach's, is uncertain by more than a simple one's).
bool sameTouches(const TouchCurves& a, const TouchCurves& b, const Volume& v) {
  const Vec3 cell(v.spacing(0), v.spacing(1), v.spacing(2));
  const auto near = [&](const Vec3& q, const TouchCurves& other) {
    for (const Vec3& p : other.points)
      if (((p - q).cwiseQuotient(cell)).norm() < 0.1) return true;
    for (const std::vector<Vec3>& curve : other.curves)
      for (std::size_t k = 0; k + 1 < curve.size(); ++k) {
        const Vec3 x = (q - curve[k]).cwiseQuotient(cell),
                   d = (curve[k + 1] - curve[k]).cwiseQuotient(cell);
        const double t = std::clamp(x.dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
        if ((x - t * d).norm() < 0.1) return true;
      }
    return false;
  };
  // Every point alone, and some 200 vertices spread over the curves (each against every piece
  // of the other's: no more, for curves of tens of thousands of vertices).
  const auto within = [&](const TouchCurves& from, const TouchCurves& to) {
    for (const Vec3& p : from.points)
      if (!near(p, to)) return false;
    std::size_t vertices = 0;
    for (const std::vector<Vec3>& curve : from.curves) vertices += curve.size();
    const std::size_t stride = std::max<std::size_t>(1, vertices / 200);
    std::size_t n = 0;
    for (const std::vector<Vec3>& curve : from.curves)
      for (const Vec3& p : curve)
        if (n++ % stride == 0 && !near(p, to)) return false;
    return true;
  };
  return within(a, b) && within(b, a);
}

/// The cut, as the legend says it: "cut away: 0.6 r_{1} − 0.8 r_{2} + 0.5 r_{3} > 0"; "" for
/// none.
std::string cutText(const Panel& panel, const Box& box) {
  if (!panel.options.contains("cut_point") || !panel.options.contains("cut_normal")) return "";
  const std::vector<double> p = panel.numbers("cut_point", {}), n = panel.numbers("cut_normal", {});
  std::string sum;
  for (int a = 0; a < 3; ++a) {
    if (n[a] == 0) continue;
    // The coordinate's name alone: the axis title less its unit.
    const std::string name = box.title[a].substr(0, box.title[a].rfind(" ("));
    const double size = std::abs(n[a]);
    sum += (sum.empty() ? (n[a] < 0 ? "−" : "") : (n[a] < 0 ? " − " : " + ")) +
           (size == 1 ? "" : formatNumber(size) + " ") + name;
  }
  const double offset = n[0] * p[0] + n[1] * p[1] + n[2] * p[2];
  // The offset's unit, where the coordinates of the normal share one.
  std::string unit = "?";
  for (int a = 0; a < 3; ++a)
    if (n[a] != 0) {
      const std::string own = box.angles[a] ? "°" : " mm";
      unit = unit == "?" || unit == own ? own : "";
    }
  return "cut away: " + sum + " > " + formatNumber(offset, "%.4g") +
         (offset == 0 || unit == "?" ? "" : unit);
}

std::vector<std::string> isosurfaceStatements(const Panel& panel, const Scene& scene,
                                              const Figure& fig) {
  (void)panel;
  const SampledVolume& s = fig.volume();
  const Mechanism& m = *scene.mechanism;
  if (const auto z = zeroEverywhereStatement(Field::DetDOmega, s, m)) return {*z};
  std::vector<std::string> said;
  const VolumeTouches* typeII = touchesOf(fig, Field::DetDOmega);
  const VolumeTouches* typeI = touchesOf(fig, Field::Reach);
  const bool touchesII = typeII && (!typeII->found.curves.empty() || !typeII->found.points.empty());
  // Said only when nothing is drawn: across the ball's sphere a sliver of surface can come from
  // a grid edge to a sample outside the domain.
  if (fig.curves && trianglesOf(fig.curves, Field::DetDOmega) == 0 && !touchesII)
    if (const auto none = noCrossingStatement(Field::DetDOmega, 0, s, m)) said.push_back(*none);
  // What no surface shows: zeros without a sign change, as curves (tubes) and points (balls).
  const std::string label = fieldLabel(Field::DetDOmega, m);
  const auto count = [](std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  const bool coincide = touchesII && typeI && sameTouches(typeII->found, typeI->found, s.volume);
  if (coincide)
    said.push_back(label +
                   " and det C touch zero along the same curves: type I and type II "
                   "singularities coincide there");
  if (touchesII) {
    const TouchCurves& t = typeII->found;
    std::string where;
    if (!t.curves.empty())
      where = "along curves (tubes; " + count(t.curves.size(), "piece", "pieces") +
              " in these coordinates)";
    if (!t.points.empty())
      where += (where.empty() ? "at " : " and at ") + count(t.points.size(), "point", "points") +
               " (balls)";
    said.push_back(label + " touches zero without changing sign " + where +
                   ": singular there, though no surface of a sign change shows it");
  }
  if (typeI && !coincide && (!typeI->found.curves.empty() || !typeI->found.points.empty()))
    said.push_back("det C touches zero without changing sign along " +
                   count(typeI->found.curves.size() + typeI->found.points.size(), "curve or point",
                         "curves and points") +
                   " (thin vermillion tubes and balls): " + std::string(m.typeIMeaning()));
  // What the certificates could not prove: with no bounds at all, one sentence for both fields.
  const auto unbounded = [](const VolumeTouches* t) { return t && !t->certificate.bounded; };
  if (unbounded(typeII) || unbounded(typeI)) {
    // Over a volume, det D_ω is bounded where det Q is a polynomial of the positions and of the
    // angles' sines and cosines (not for a design whose det Q is no polynomial of R), det C where
    // the legs' margins of reach are (touch_certificate.hpp): neither where the angles are no
    // product of turns by whole multiples of them.
    // Why each is unbounded: the design (det D_ω, where det Q is no polynomial of R), or the
    // coordinates; where the coordinates are a series', a fit that failed is the design's.
    const bool seriesAngles = seriesCoordinates(m, *scene.parametrisation);
    const bool typeIIForCoordinates = !seriesAngles && m.rotationDegree() > 0;
    const bool typeIForCoordinates = !seriesAngles;
    const auto reason = [](bool forCoordinates) {
      return std::string(forCoordinates ? "not in these coordinates" : "not for this design");
    };
    const std::string polynomial = " of the positions and of the angles' sines and cosines";
    std::string why;
    if (unbounded(typeII) && unbounded(typeI) && typeIIForCoordinates == typeIForCoordinates)
      why = "over a volume loci bounds them only where they are polynomials" + polynomial + ": " +
            reason(typeIForCoordinates);
    else if (unbounded(typeII) && unbounded(typeI))
      why = "over a volume loci bounds " + label + " only where it is a polynomial" + polynomial +
            ", " + reason(typeIIForCoordinates) +
            ", and det C only where the legs' margins of reach are, " + reason(typeIForCoordinates);
    else if (unbounded(typeII))
      why = "over a volume loci bounds it only where it is a polynomial" + polynomial + ": " +
            reason(typeIIForCoordinates);
    else
      why = "over a volume loci bounds it only where the legs' margins of reach are polynomials" +
            polynomial + ": " + reason(typeIForCoordinates);
    said.push_back("not proved: that " +
                   (unbounded(typeII) && unbounded(typeI) ? label + " and det C have"
                    : unbounded(typeII)                   ? label + " has"
                                                          : std::string("det C has")) +
                   " no zero without a sign change here but those drawn (" + why + ")");
  }
  const std::vector<Quantity> q = m.coordinates(*scene.parametrisation);
  for (const VolumeTouches* t : {typeII, typeI}) {
    if (!t || !t->certificate.bounded) continue;
    const TouchCurveCertificate& c = t->certificate;
    const std::string unproved = "not proved: that " + (t == typeII ? label : "det C") +
                                 " has no zero without a sign change here but those drawn";
    if (!c.complete) {
      said.push_back(unproved + " (its bounds stopped after " + std::to_string(c.boxes) +
                     " boxes)");
      continue;
    }
    if (c.unexplained > 0) {
      const Volume& v = s.volume;
      char where[240];
      std::snprintf(where, sizeof where,
                    ", at %d place%s its bounds do not decide (the first at %s = %.4g, %s = %.4g, "
                    "%s = %.4g)",
                    c.unexplained, c.unexplained == 1 ? "" : "s",
                    q[static_cast<std::size_t>(v.axes[0])].label.c_str(), c.firstUnexplained[0],
                    q[static_cast<std::size_t>(v.axes[1])].label.c_str(), c.firstUnexplained[1],
                    q[static_cast<std::size_t>(v.axes[2])].label.c_str(), c.firstUnexplained[2]);
      said.push_back(unproved + where);
    }
  }
  for (const VolumeTouches* t : {typeII, typeI})
    if (t && t->report.surfaceSeeds > 0)
      said.push_back((t == typeII ? label : std::string("det C")) +
                     " also touches zero without changing sign on surfaces of these coordinates, "
                     "which are not drawn");
  // A working mode's reach.
  if (hasField(m, Field::Reach)) {
    std::size_t out = 0, all = 0;
    const std::vector<double>& detC = s[Field::DetC];
    s.volume.forEachSampleInDomain([&](std::size_t index, const Vec3&) {
      ++all;
      out += std::isnan(detC[index]);
    });
    if (out > 0) {
      char share[160];
      std::snprintf(
          share, sizeof share,
          "%.1f %% of the volume is out of reach of working mode %s, bounded by "
          "det C = 0 (type I)",
          100.0 * static_cast<double>(out) / static_cast<double>(std::max<std::size_t>(all, 1)),
          m.workingMode().c_str());
      said.emplace_back(share);
    }
  }
  return said;
}

void drawIsosurface(PanelCanvas& canvas, const Panel& panel, const Scene& scene,
                    const Figure& fig) {
  const FigureStyle& style = canvas.style();
  const double W = canvas.width(), H = canvas.height(), gap = style.gap();
  const bool lengths = inLengths(panel);
  const Box box = lengths
                      ? lengthsBox(fig.curves, scene.equalAspect)
                      : coordinateBox(fig.volume().volume, scene.coordinates(), scene.equalAspect);
  const Vec3 view = viewDirection(panel.number("azimuth", 37.5), panel.number("elevation", 28));
  const std::vector<std::string> said = isosurfaceStatements(panel, scene, fig);

  // The legend's column: a swatch and a line per side.
  const TextStyle label{style.labelFont()}, heading{style.headingFont()};
  const std::string name = fieldLabel(Field::DetDOmega, *scene.mechanism);
  const std::array<std::string, 2> entries =
      lengths
          ? std::array<std::string, 2>{"side where the two modes exist", "side without these two"}
          : std::array<std::string, 2>{"side facing " + name + " > 0",
                                       "side facing " + name + " < 0"};
  const std::string legendTitle =
      lengths ? name + " = 0 at the lengths of its\nposes: two assembly modes meet" : name + " = 0";
  // Below the entries: the ball's circles, and the cut.
  std::vector<std::string> notes;
  if (const double radius = fig.volume().volume.ballRadiusDeg; radius > 0 && !lengths)
    notes.push_back("grey circles: the ball |r| = " + formatNumber(radius) + "°");
  if (const std::string cut = cutText(panel, box); !cut.empty()) notes.push_back(cut);
  const PanelOverlays overlays = panelOverlays(panel, scene);
  if (!overlays.path.empty()) {
    char span[96];
    std::snprintf(span, sizeof span, "black line: the path, t from %.4g to %.4g",
                  overlays.path.front().t, overlays.path.back().t);
    notes.emplace_back(span);
    notes.emplace_back("(drawn over the surface, never hidden by it)");
    notes.push_back(overlays.crossings.empty()
                        ? "it does not cross " + name + " = 0"
                        : std::string(typeIAmong(overlays.crossings)
                                          ? "black balls: where it crosses, or meets the "
                                            "boundary of reach, "
                                          : "black balls: where it crosses, ") +
                              crossingTimes(overlays.crossings));
  }
  const std::vector<std::string> markLabels = panel.texts(kMarkLabelsKey.key, {});
  const auto markName = [&](std::size_t n) {
    return n < markLabels.size() ? markLabels[n] : std::to_string(n + 1);
  };
  for (std::size_t n = 0; n < overlays.marks.size(); ++n)
    notes.push_back("green ball " + markName(n) + ": " +
                    poseText(overlays.marks[n], scene.coordinates()));
  // A side is named only when the surface is drawn: a design singular everywhere draws none.
  const bool surfaceDrawn = trianglesOf(fig.curves, Field::DetDOmega) > 0;
  const std::array<std::array<double, 3>, 2> colours = sideColours(scene.colourMap);
  // The legend's swatches: the two sides, then what a working mode and zeros without a sign
  // change add.
  struct Entry {
    std::array<double, 3> colour;
    std::string text;
  };
  std::vector<Entry> swatches;
  if (surfaceDrawn)
    for (int k = 0; k < 2; ++k) swatches.push_back({colours[k], entries[k]});
  const bool typeISurface = !lengths && trianglesOf(fig.curves, Field::Reach) > 0;
  if (typeISurface)
    swatches.push_back({typeIColour(), "det C = 0 (type I): the boundary of reach"});
  const VolumeTouches* touchesII = lengths ? nullptr : touchesOf(fig, Field::DetDOmega);
  const VolumeTouches* touchesI = lengths ? nullptr : touchesOf(fig, Field::Reach);
  const bool coincide =
      touchesII && touchesI && sameTouches(touchesII->found, touchesI->found, fig.volume().volume);
  const auto found = [](const VolumeTouches* t) {
    return t && (!t->found.curves.empty() || !t->found.points.empty());
  };
  if (found(touchesII))
    swatches.push_back({{kBlue[0], kBlue[1], kBlue[2]},
                        name + " = 0 without a sign change" + (coincide ? ", det C = 0 too" : "")});
  if (found(touchesI) && !coincide)
    swatches.push_back({{kTypeIColour[0], kTypeIColour[1], kTypeIColour[2]},
                        "det C = 0 without a sign change (type I)"});
  const double swatch = 0.8 * measureText("0", heading)[1];
  double entryWidth = measureText(legendTitle, heading)[0] - swatch - gap;
  for (const Entry& e : swatches) entryWidth = std::max(entryWidth, measureText(e.text, label)[0]);
  for (const std::string& note : notes)
    entryWidth = std::max(entryWidth, measureText(note, label)[0] - swatch - gap);
  const double column = swatch + gap + entryWidth + 5 * gap;
  // The plot has the whole panel; the legend stands in its top right corner, which the box
  // leaves empty in the default view (a camera turned far round may put the box under it).
  vtkRenderer* r = canvas.addSceneRenderer(0, 0, W, H);
  // The legend's height (as drawn below), and the statements' over the plot.
  const double legendHeight = 4 * gap + measureText(legendTitle, heading)[1] + 2 * gap +
                              static_cast<double>(swatches.size()) * 1.6 * swatch +
                              static_cast<double>(notes.size()) * 1.4 * swatch;
  std::string statement;
  for (const std::string& line : said)
    statement += (statement.empty() ? "" : "\n") + wrapText(line, label, W - column - 6 * gap);
  const double statementRoom = statement.empty() ? 0.0 : 4 * gap + measureText(statement, label)[1];
  // The box and its labels beside the legend, or under it, whichever shows them the larger.
  frameCamera(r, box, view, style,
              {{gap, gap, W - column, H - std::max(gap, statementRoom)},
               {gap, gap, W - gap, H - std::max(legendHeight, statementRoom)}});
  const double worldPerPixel = worldPerPixelAtFocus(r);
  // The cut, for everything drawn in the box but the path and the marks: the part on the side
  // the normal points to goes (an OpenGL clip plane keeps the side its normal points to;
  // normals transform by the inverse scaling).
  vtkSmartPointer<vtkPlane> cut;
  if (const auto point = panel.options.find("cut_point"), normal = panel.options.find("cut_normal");
      point != panel.options.end() && normal != panel.options.end()) {
    const std::vector<double>& p = std::get<std::vector<double>>(point->second.value);
    const std::vector<double>& n = std::get<std::vector<double>>(normal->second.value);
    cut = vtkSmartPointer<vtkPlane>::New();
    cut->SetOrigin(box.world(Vec3(p[0], p[1], p[2])).data());
    cut->SetNormal(-n[0] / box.scale[0], -n[1] / box.scale[1], -n[2] / box.scale[2]);
  }
  if (surfaceDrawn) {
    vtkNew<DrainingPolyDataMapper> mapper;
    mapper->SetInputData(worldSurface(fig.curves, box, lengths));
    mapper->ScalarVisibilityOff();
    if (cut) mapper->AddClippingPlane(cut);
    vtkNew<vtkActor> surface;
    surface->SetMapper(mapper);
    vtkNew<vtkProperty> back;
    for (vtkProperty* p : {surface->GetProperty(), back.Get()}) {
      p->SetAmbient(0.3);
      p->SetDiffuse(0.7);
      p->SetSpecular(0.1);
      p->SetSpecularPower(20);
    }
    surface->GetProperty()->SetColor(colours[0][0], colours[0][1], colours[0][2]);
    back->SetColor(colours[1][0], colours[1][1], colours[1][2]);
    surface->SetBackfaceProperty(back);
    r->AddActor(surface);
  }
  // The boundary of a working mode's reach (type I), both sides in its colour.
  if (typeISurface) {
    vtkNew<DrainingPolyDataMapper> mapper;
    mapper->SetInputData(worldSurface(fig.curves, box, false, Field::Reach));
    mapper->ScalarVisibilityOff();
    if (cut) mapper->AddClippingPlane(cut);
    vtkNew<vtkActor> boundary;
    boundary->SetMapper(mapper);
    vtkProperty* p = boundary->GetProperty();
    p->SetAmbient(0.3);
    p->SetDiffuse(0.7);
    p->SetSpecular(0.1);
    p->SetSpecularPower(20);
    const std::array<double, 3> c = typeIColour();
    p->SetColor(c[0], c[1], c[2]);
    r->AddActor(boundary);
  }
  // Zeros without a sign change: tubes along their curves, balls at their points; det C's
  // thinner, where they are not det D_ω's too.
  const auto tubes = [&](const TouchCurves& t, const double colour[3], double radiusPixels) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    for (const std::vector<Vec3>& curve : t.curves) {
      lines->InsertNextCell(static_cast<vtkIdType>(curve.size()));
      for (const Vec3& q : curve)
        lines->InsertCellPoint(points->InsertNextPoint(box.world(q).data()));
    }
    const double radius = radiusPixels * worldPerPixel * style.scale;
    if (lines->GetNumberOfCells() > 0) {
      vtkNew<vtkPolyData> data;
      data->SetPoints(points);
      data->SetLines(lines);
      vtkNew<vtkTubeFilter> tube;
      tube->SetInputData(data);
      tube->SetRadius(radius);
      tube->SetNumberOfSides(12);
      tube->CappingOn();
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(tube->GetOutputPort());
      mapper->ScalarVisibilityOff();
      if (cut) mapper->AddClippingPlane(cut);
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
      r->AddActor(actor);
    }
    for (const Vec3& q : t.points) {
      vtkNew<vtkSphereSource> ball;
      ball->SetCenter(box.world(q).data());
      ball->SetRadius(2 * radius);
      ball->SetThetaResolution(16);
      ball->SetPhiResolution(12);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(ball->GetOutputPort());
      if (cut) mapper->AddClippingPlane(cut);
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
      r->AddActor(actor);
    }
  };
  if (found(touchesII)) tubes(touchesII->found, kBlue, 2.5);
  if (found(touchesI) && !coincide) tubes(touchesI->found, kTypeIColour, 1.5);
  // The rotation vector's ball: its three great circles in the coordinate planes, in grey.
  if (const double radius = fig.volume().volume.ballRadiusDeg; radius > 0 && !lengths) {
    Lines circles;
    constexpr int kArcs = 180;
    for (int axis = 0; axis < 3; ++axis)
      for (int k = 0; k < kArcs; ++k) {
        const auto at = [&](int n) {
          const double a = 2 * std::numbers::pi * n / kArcs;
          Vec3 q = Vec3::Zero();
          q[(axis + 1) % 3] = radius * std::cos(a);
          q[(axis + 2) % 3] = radius * std::sin(a);
          return box.world(q);
        };
        circles.add(at(k), at(k + 1));
      }
    r->AddActor(circles.actor(kGrey, style.grid()));
  }
  addAxesBox(r, axesOf(box, view), style, &canvas.ticks());

  // The path, its crossings and the marks, where the panel draws its poses (their coordinates,
  // or their lengths), over the surface: a path inside the surface's folds would be hidden.
  vtkRenderer* over = overlays.path.empty() && overlays.marks.empty() ? r : canvas.addOverlay(r);
  const Parametrisation& c = *scene.parametrisation;
  const std::array<int, 3>& axes = fig.volume().volume.axes;  // a pose's free coordinates
  const auto placed = [&](const PoseVector& q) {
    return box.world(lengths ? actuatorLengths(scene.manipulator,
                                               c.orientation(radians(Vec3(q.head<3>()))).rotation)
                             : Vec3(q[axes[0]], q[axes[1]], q[axes[2]]));
  };
  if (!overlays.path.empty()) {
    Lines line;
    const int pieces = lengths ? 16 : 1;  // a straight stretch of coordinates bends in lengths
    for (std::size_t n = 0; n + 1 < overlays.path.size(); ++n)
      for (int k = 0; k < pieces; ++k) {
        const PoseVector& a = overlays.path[n].coordinates;
        const PoseVector step = (overlays.path[n + 1].coordinates - a) / pieces;
        line.add(placed(a + k * step), placed(a + (k + 1) * step));
      }
    over->AddActor(line.actor(kBlack, 1.5 * style.line()));
  }
  const auto balls = [&](const std::vector<PoseVector>& at, const double colour[3]) {
    for (const PoseVector& q : at) {
      vtkNew<vtkSphereSource> ball;
      ball->SetCenter(placed(q).data());
      ball->SetRadius(5 * worldPerPixel * style.scale);
      ball->SetThetaResolution(16);
      ball->SetPhiResolution(12);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(ball->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
      over->AddActor(actor);
    }
  };
  std::vector<PoseVector> crossings;
  for (const PoseCrossing& x : overlays.crossings) crossings.push_back(x.coordinates);
  balls(crossings, kBlack);
  balls(overlays.marks, kGreen);
  // Each mark's number (or label) beside its ball, over the surface.
  for (std::size_t n = 0; n < overlays.marks.size(); ++n)
    addText(over, markName(n), TextStyle{style.labelFont(), false, kBlack},
            Anchor::inWorld(placed(overlays.marks[n])), VTK_TEXT_LEFT, VTK_TEXT_BOTTOM,
            6 * style.scale, 6 * style.scale);

  // The legend: its title, then a swatch and a label per side.
  const double x0 = W - column + 2 * gap;
  double y = H - 4 * gap;
  addText(r, legendTitle, heading, Anchor::inViewport(x0 / W, y / H), VTK_TEXT_LEFT, VTK_TEXT_TOP);
  y -= measureText(legendTitle, heading)[1] + 2 * gap;
  for (const Entry& e : swatches) {
    const double mid = y - 0.5 * swatch;
    addSwatch(r, e.colour.data(), {x0, mid - 0.5 * swatch, x0 + swatch, mid + 0.5 * swatch});
    addText(r, e.text, label, Anchor::inViewport((x0 + swatch + gap) / W, mid / H), VTK_TEXT_LEFT,
            VTK_TEXT_CENTERED);
    y -= 1.6 * swatch;
  }
  for (const std::string& note : notes) {
    addText(r, note, label, Anchor::inViewport(x0 / W, (y - 0.2 * swatch) / H), VTK_TEXT_LEFT,
            VTK_TEXT_TOP);
    y -= 1.4 * swatch;
  }
  // What the panel must say in words, on top of the plot.
  if (!statement.empty())  // left of the legend's column, over the plot
    addText(r, statement, TextStyle{style.labelFont(), false, kBlack},
            Anchor::inViewport(3 * gap / W, 1), VTK_TEXT_LEFT, VTK_TEXT_TOP, 0, -3 * gap);
}

class IsosurfacePanel final : public PanelKind {
 public:
  bool drawsAPicture() const override { return true; }
  const PanelDeclaration& declaration() const override { return isosurfaceDeclaration(); }

  std::vector<CurveRequest> curves(const Panel&) const override {
    return {{Field::DetDOmega, 0.0}};
  }

  // The surface's vertices grow as the samples to the power 2/3 (the paper's design: 9.2 per
  // n^{2/3} over the angle cube), each with its double-precision arrays, its two triangles and
  // their drawn copies, some 300 bytes: measured (BENCHMARKS.md), 3 kB per n^{2/3} errs high.
  double estimateBytes(const Panel&, double samples, double) const override {
    return 3000.0 * std::pow(samples, 2.0 / 3.0);
  }

  std::string titlePhrase(const Panel& panel, const Mechanism& mechanism) const override {
    return "the singularity surface " + fieldLabel(Field::DetDOmega, mechanism) + " = 0" +
           (inLengths(panel) ? " in actuator lengths" : "");
  }

  std::vector<std::string> statements(const Panel& panel, const Scene& scene,
                                      const Figure& figure) const override {
    return isosurfaceStatements(panel, scene, figure);
  }

  void draw(PanelCanvas& canvas, const Panel& panel, const Scene& scene,
            const Figure& figure) const override {
    drawIsosurface(canvas, panel, scene, figure);
  }
};

}  // namespace

const PanelKind& isosurfacePanelKind() {
  static const IsosurfacePanel kind;
  return kind;
}

}  // namespace loci
