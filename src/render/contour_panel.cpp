/// @file contour_panel.cpp
/// @brief The `contour` panel kind: the level curves of one field in the plane, refined onto
/// the exact curves, in a frame at equal aspect (or free) with margins measured for its labels.
/// det D = 0 is drawn as its factors' zero sets: the manipulator's (det D_ω = 0, blue) and the
/// parametrisation's (det E = 0, grey). Several levels get in-line labels, in colours apart from
/// those of the actuator lengths. A level the field never reaches is said in the panel.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkClipDataSet.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "fields/common_points.hpp"
#include "fields/refine.hpp"
#include "figure/ink_map.hpp"
#include "figure/panel_declarations.hpp"
#include "figure/statements.hpp"
#include "figure/ticks.hpp"
#include "figure/titles.hpp"
#include "kinematics/forward_position.hpp"
#include "render/drawing.hpp"
#include "render/figure.hpp"
#include "render/overlays.hpp"
#include "render/panel_canvas.hpp"
#include "render/plot_key.hpp"
#include "render/text.hpp"

namespace loci {
namespace {

/// A curve family with less ink of its own (not under the frame, not under other curves) than
/// a stroke this many pixels long at scale 1 is not named in the key: a reader could not find it.
/// (At scale 1 a curve is 2 pixels wide: 6 pixels.)
constexpr double kOwnInkLength = 3;

/// The ink map's family for what is drawn over the curves (the path, the disc's circle).
constexpr int kOverlayInk = 253;

/// The edge of the rotation vector's ball in a plane: dark grey, apart from the frame's black.
constexpr double kDiscEdge[3] = {0.35, 0.35, 0.35};

/// Poses out of the working modes' reach: shaded light grey (its key entry in darker grey).
constexpr double kOutOfReach[3] = {0.88, 0.88, 0.88};

/// The part of the plane out of reach (`reach` < 0), as polygons cut exactly along the margin's
/// linear interpolation in each cell; empty for a family without working modes.
vtkSmartPointer<vtkPolyData> outOfReachRegion(const Figure& fig, const Mechanism& mechanism) {
  auto region = vtkSmartPointer<vtkPolyData>::New();
  if (!hasField(mechanism, Field::Reach)) return region;
  vtkNew<vtkImageData> image;
  image->ShallowCopy(fig.fields);
  image->GetPointData()->SetActiveScalars(std::string(fieldName(Field::Reach)).c_str());
  vtkNew<vtkClipDataSet> clip;
  clip->SetInputData(image);
  clip->SetValue(0);
  clip->InsideOutOn();  // where reach < 0
  clip->Update();
  // Its cells (triangles, quadrilaterals, polygons of the plane's cells cut) as polygons.
  vtkUnstructuredGrid* cut = clip->GetOutput();
  if (cut->GetNumberOfCells() == 0 || cut->GetPoints() == nullptr) return region;
  vtkNew<vtkCellArray> polygons;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < cut->GetNumberOfCells(); ++cell) {
    cut->GetCellPoints(cell, ids);
    if (ids->GetNumberOfIds() >= 3) polygons->InsertNextCell(ids);
  }
  region->SetPoints(cut->GetPoints());
  region->SetPolys(polygons);
  return region;
}

/// The fraction of the plane's samples out of reach.
double outOfReachFraction(const Figure& fig, const Mechanism& mechanism) {
  if (!hasField(mechanism, Field::Reach)) return 0;
  const std::vector<double>& reach = fig.plane()[Field::Reach];
  const auto out = std::count_if(reach.begin(), reach.end(), [](double x) { return x < 0; });
  return reach.empty() ? 0.0 : static_cast<double>(out) / static_cast<double>(reach.size());
}

/// fields = ["L1", "L2", "L3"] with one level each: the three length level curves and where they
/// meet, the forward-kinematics solutions in the plane.
bool threeLengths(const Panel& panel) {
  return panel.fields == std::vector<Field>{Field::L1, Field::L2, Field::L3};
}

/// The (field, level) pairs drawn: the one field at each level, or each length at its own.
std::vector<CurveRequest> drawnCurves(const Panel& panel) {
  const std::vector<double> levels = panel.numbers("levels", kContourDefaultLevels);
  std::vector<CurveRequest> wanted;
  for (std::size_t n = 0; n < levels.size(); ++n)
    wanted.push_back({threeLengths(panel) ? panel.fields[n] : panel.fields[0], levels[n]});
  return wanted;
}

/// A ramp from dark purple to reddish purple, for the levels other than a determinant's zero,
/// away from the blue, vermillion and green of the actuator lengths and from the grey of the
/// parametrisation's lines.
void levelColour(std::size_t k, std::size_t count, double rgb[3]) {
  constexpr double dark[3] = {0.22, 0.0, 0.33}, light[3] = {0.85, 0.37, 0.63};
  const double t = count <= 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(count - 1);
  for (int c = 0; c < 3; ++c) rgb[c] = dark[c] + t * (light[c] - dark[c]);
}

/// The points where `field` (or a factor of det D) is zero without changing sign.
std::vector<Vec2> touchPointsOf(Field field, const Figure& fig, bool parametrisation) {
  std::vector<Vec2> points;
  for (const TouchZeros& t : fig.touches)
    if (t.field == field && (t.factor == Field::DetE) == parametrisation)
      points.insert(points.end(), t.points.begin(), t.points.end());
  return points;
}

/// The curves along which `field` (or a factor of det D) is zero without changing sign.
std::vector<std::vector<Vec2>> touchCurvesOf(Field field, const Figure& fig, bool parametrisation) {
  std::vector<std::vector<Vec2>> curves;
  for (const TouchZeros& t : fig.touches)
    if (t.field == field && (t.factor == Field::DetE) == parametrisation)
      curves.insert(curves.end(), t.curves.begin(), t.curves.end());
  return curves;
}

/// Whether every point of `a` is one of `b` (within a thousandth of a grid cell), and `a` is not
/// empty: where type II and type I singular points coincide.
bool allAmong(const std::vector<Vec2>& a, const std::vector<Vec2>& b, const Plane& plane) {
  const Vec2 cell(plane.uSpacing(), plane.vSpacing());
  return !a.empty() && std::all_of(a.begin(), a.end(), [&](const Vec2& x) {
    return std::any_of(b.begin(), b.end(), [&](const Vec2& y) {
      return ((x - y).array() / cell.array()).abs().maxCoeff() < 1e-3;
    });
  });
}

/// The sentences a contour panel says, in markup.
std::vector<std::string> contourStatements(const Panel& panel, const Scene& scene,
                                           const Figure& fig) {
  std::vector<std::string> said;
  for (const auto& [f, level] : drawnCurves(panel)) {
    if (level == 0) {
      if (const auto s = zeroEverywhereStatement(f, fig.plane(), *scene.mechanism)) {
        said.push_back(*s);
        continue;
      }
      // det D = 0 is drawn as its factors' zero sets: say when the manipulator's is empty
      // because its determinant vanishes everywhere.
      if (const auto& factors = describe(f).zeroSetFactors)
        if (const auto s = zeroEverywhereStatement((*factors)[0], fig.plane(), *scene.mechanism)) {
          said.push_back(*s);
          continue;
        }
    }
    // A level the samples do not reach may still be touched between them (below).
    const Field field = f;  // a lambda may not capture a structured binding (clang 14)
    const bool touched =
        level == 0 && std::any_of(fig.touches.begin(), fig.touches.end(), [&](const TouchZeros& t) {
          return t.field == field && (!t.points.empty() || !t.curves.empty());
        });
    if (touched) continue;
    // det C's zero set of a family with working modes is its margin's (levelCurves).
    const Field traced = f == Field::DetC && level == 0 && hasField(*scene.mechanism, Field::Reach)
                             ? Field::Reach
                             : f;
    if (const auto s = unreachedLevelStatement(traced, level, fig.plane(), *scene.mechanism))
      said.push_back(*s);
  }
  if (const double out = outOfReachFraction(fig, *scene.mechanism); out > 0) {
    char sentence[160];
    std::snprintf(sentence, sizeof sentence,
                  "%.1f %% of the plane is out of reach (shaded): no working mode reaches it, and "
                  "no field is drawn there",
                  100 * out);
    said.push_back(sentence);
  }
  // Zeros that no curve shows: where a determinant touches zero and turns back (only in a panel
  // that draws its loci). A type II panel of a family with working modes says its type I
  // points too, and where the two coincide.
  const Field own = panel.fields[0];
  const std::vector<double> levels = panel.numbers("levels", kContourDefaultLevels);
  if (threeLengths(panel) || !describe(own).signedAboutZero ||
      std::find(levels.begin(), levels.end(), 0.0) == levels.end())
    return said;
  const bool withTypeI = own != Field::DetC && hasField(*scene.mechanism, Field::Reach);
  const std::vector<Vec2> typeII = touchPointsOf(own, fig, false);
  const std::vector<Vec2> typeI =
      withTypeI ? touchPointsOf(Field::DetC, fig, false) : std::vector<Vec2>{};
  const bool coincide =
      allAmong(typeII, typeI, fig.plane().plane) && allAmong(typeI, typeII, fig.plane().plane);
  if (coincide)
    said.push_back(fieldLabel(own, *scene.mechanism) + " and det C touch zero at the same " +
                   std::to_string(typeII.size()) +
                   " points: type I and type II singularities coincide there");
  for (const TouchZeros& t : fig.touches) {
    if (!(t.field == own || (withTypeI && t.field == Field::DetC))) continue;
    const std::string label =
        fieldLabel(t.factor == Field::Reach ? t.field : t.factor, *scene.mechanism);
    const std::string meaning = t.factor == Field::DetE
                                    ? "the angles are singular there"
                                    : "singular there, though no curve of a sign change shows it";
    if (!t.points.empty() && !coincide)
      said.push_back(
          label + " touches zero without changing sign at " + std::to_string(t.points.size()) +
          (t.points.size() == 1 ? " point" : " points") + " of the plane (●): " + meaning);
    if (!t.curves.empty() && t.field == own)  // a type II panel draws type I's points alone
      said.push_back(
          label + " touches zero without changing sign along lines of the plane (┅): " + meaning);
    // What the certificate could not prove.
    const TouchCertificateReport& c = t.certificate;
    const std::string unproved =
        "not proved: that " + label + " has no zero without a sign change here but those drawn";
    if (!c.bounded) {
      said.push_back(unproved + " (loci has no bounds on it over this family's planes)");
      continue;
    }
    if (!c.complete) {
      said.push_back(unproved + " (its bounds stopped after " + std::to_string(c.boxes) +
                     " boxes)");
      continue;
    }
    if (c.besideReach > 0) {
      // The band of boxes within 16 turns (MotionBound::spread, h_u + h_v) of the boundary.
      char band[160];
      std::snprintf(band, sizeof band,
                    ", within about %.2g° of the boundary of reach, where its bounds grow without "
                    "limit",
                    c.besideReachWithin);
      said.push_back(unproved + band);
    }
    if (c.unexplained > 0) {
      const Plane& plane = fig.plane().plane;
      const std::vector<Quantity> q = scene.mechanism->coordinates(*scene.parametrisation);
      char where[200];
      std::snprintf(where, sizeof where,
                    ", at %d place%s its bounds do not decide (the first at %s = %.4g, %s = %.4g)",
                    c.unexplained, c.unexplained == 1 ? "" : "s",
                    q[static_cast<std::size_t>(plane.uAxis())].label.c_str(), c.firstUnexplained[0],
                    q[static_cast<std::size_t>(plane.vAxis())].label.c_str(),
                    c.firstUnexplained[1]);
      said.push_back(unproved + where);
    }
  }
  return said;
}

/// Where a level's label may go: vertices along its polylines, longest polylines first, at
/// the middle, then the quarters, then the eighths of each.
std::vector<Vec2> labelCandidates(vtkPolyData* curves) {
  std::vector<std::vector<vtkIdType>> lines;
  vtkNew<vtkIdList> ids;
  vtkCellArray* cells = curves->GetLines();
  for (cells->InitTraversal(); cells->GetNextCell(ids);) {
    std::vector<vtkIdType>& line = lines.emplace_back();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) line.push_back(ids->GetId(k));
  }
  std::stable_sort(lines.begin(), lines.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  std::vector<Vec2> candidates;
  for (const auto& line : lines)
    for (double t : {0.5, 0.25, 0.75, 0.125, 0.875, 0.375, 0.625}) {
      double x[3];
      curves->GetPoint(line[static_cast<std::size_t>(t * static_cast<double>(line.size() - 1))], x);
      candidates.emplace_back(x[0], x[1]);
    }
  return candidates;
}

/// One family of curves the panel draws: the curves of one (field, level), the manipulator's or
/// the parametrisation's, in one colour, with the key entry that names it (none: "").
struct CurveFamily {
  vtkSmartPointer<vtkPolyData> curves;
  std::array<double, 3> colour{};
  std::string keyText;
  std::size_t level = 0;  ///< index into the panel's levels
  bool labelled = false;  ///< labelled on its curves with its level
};

/// How a panel's levels are drawn and named.
struct LevelPlan {
  std::vector<CurveFamily> families;
  std::string heading;
};

/// The families of curves: the three lengths in their own colours; level 0 of a determinant
/// (a field signed about zero) drawn as the singularity loci are everywhere, det D_ω = 0 blue
/// (the manipulator's) and det E = 0 grey (the parametrisation's), det D = 0 as the two; the
/// other levels in the ramp, each named in the key and labelled on its curves; one level of
/// another field in blue, as the paper draws them.
LevelPlan planLevels(const Panel& panel, const Figure& fig, const Mechanism& mechanism) {
  const std::vector<double> levels = panel.numbers("levels", kContourDefaultLevels);
  const std::vector<CurveRequest> drawn = drawnCurves(panel);
  const Field f = panel.fields[0];
  const FieldDescriptor& d = describe(f);
  LevelPlan plan;
  const auto rgb = [](const double* c) { return std::array<double, 3>{c[0], c[1], c[2]}; };
  if (threeLengths(panel)) {
    for (std::size_t n = 0; n < 3; ++n) {
      plan.families.push_back({selectCurves(fig.curves, drawn[n].field, drawn[n].level, -1),
                               rgb(kSeriesColours[n]), "━ " + fieldLabel(drawn[n].field, mechanism),
                               n, false});
      plan.heading +=
          (plan.heading.empty() ? "" : ", ") + levelsText(mechanism, drawn[n].field, {levels[n]});
    }
    return plan;
  }
  const bool determinant = d.signedAboutZero;
  const std::size_t others = static_cast<std::size_t>(std::count_if(
      levels.begin(), levels.end(), [&](double l) { return !(determinant && l == 0); }));
  const ValuesText values = valuesText(mechanism, f, levels);
  const std::string label = fieldLabel(f, mechanism);
  std::size_t ramp = 0;
  for (std::size_t n = 0; n < levels.size(); ++n) {
    if (determinant && levels[n] == 0) {
      // The singularity loci: the manipulator's (det D_ω, or det D's factor) and the
      // parametrisation's (det E, or det D's other factor).
      // det C = 0, where a leg has no length, is type I: its own colour and key entry.
      const bool angles = f == Field::DetE;
      const std::string own =
          d.zeroSetFactors ? fieldLabel((*d.zeroSetFactors)[0], mechanism) : label;
      const std::string parametrisation =
          d.zeroSetFactors ? fieldLabel((*d.zeroSetFactors)[1], mechanism) : label;
      if (f == Field::DetC || f == Field::Reach)
        plan.families.push_back(
            {selectCurves(fig.curves, f, 0, 0), rgb(kTypeIColour),
             "━ " + own + " = 0: " + std::string(mechanism.typeIMeaning()) + " (type I)", n,
             false});
      else if (!angles)
        plan.families.push_back({selectCurves(fig.curves, f, 0, 0), rgb(kBlue),
                                 "━ " + own + " = 0: the manipulator", n, false});
      // A family with working modes: its type I loci beside its type II (figure.cpp traces them).
      if (f != Field::DetC && f != Field::Reach && !angles && hasField(mechanism, Field::Reach))
        plan.families.push_back(
            {selectCurves(fig.curves, Field::DetC, 0, 0), rgb(kTypeIColour),
             "━ det C = 0: " + std::string(mechanism.typeIMeaning()) + " (type I)", n, false});
      if (angles || d.zeroSetFactors)
        plan.families.push_back({selectCurves(fig.curves, f, 0, angles ? 0 : 1), rgb(kGrey),
                                 "━ " + parametrisation + " = 0: the parametrisation only", n,
                                 false});
      continue;
    }
    std::array<double, 3> colour = rgb(kBlue);
    const bool several = others > 1 || determinant;
    if (several) levelColour(ramp++, others, colour.data());
    std::string text;
    if (several) text = "━ " + label + " = " + values.values[n] + values.suffix;
    plan.families.push_back(
        {selectCurves(fig.curves, f, levels[n], 0), colour, text, n, several && levels.size() > 1});
  }
  const bool lociOnly = determinant && levels.size() == 1 && levels[0] == 0;
  plan.heading = lociOnly ? (f == Field::DetE ? "Singularities of the parametrisation, "
                                              : "Singularity loci, ") +
                                label + " = 0"
                          : levelsText(mechanism, f, levels);
  return plan;
}

/// The pixel geometry of a plot: its frame's box and its ticks.
struct PlotGeometry {
  double bx0 = 0, by0 = 0, bw = 0, bh = 0;  ///< the frame's box, pixels from the panel's corner
  AxisTicks uTicks, vTicks;
  double vLabelWidth = 0;
  double left = 0, right = 0;  ///< the margins measured for the labels and titles (pixels)
  PixelBox box() const { return {bx0, by0, bx0 + bw, by0 + bh}; }
};

/// The frame of a plot over the plane in a panel W × H pixels, with `top` pixels above it for
/// the heading and key and `outset` pixels more below and to the left for discs over the frame's
/// bottom and left edges: margins measured for the tick labels and axis titles, ticks as the
/// figure's panels over the same ranges share them.
PlotGeometry layoutPlot(const Plane& p, bool equalAspect, std::array<bool, 2> angles, double W,
                        double H, double top, const std::array<double, 2>& outset,
                        const FigureStyle& style, SharedTicks* ticks) {
  const TextStyle label{style.labelFont()}, heading{style.headingFont()};
  const double labelHeight = measureText("0", label)[1];
  const double headingHeight = measureText("0", heading)[1];
  const double gap = style.gap();
  const double u0 = p.uRange[0], u1 = p.uRange[1], v0 = p.vRange[0], v1 = p.vRange[1];
  const double bottom = gap + labelHeight + 2 * gap + headingHeight + 2 * gap + outset[1];
  const auto width = [&](const std::string& s) { return measureText(s, label)[0]; };
  const auto height = [&](const std::string&) { return labelHeight; };
  PlotGeometry g;
  g.vLabelWidth = width(formatNumber(v1, "%.0f"));
  for (int pass = 0; pass < 2; ++pass) {
    const double left = 2 * gap + headingHeight + 2 * gap + g.vLabelWidth + gap + outset[0];
    const double right = 0.5 * width(formatNumber(u1, "%.0f")) + 2 * gap;
    const double aw = std::max(W - left - right, 10.0), ah = std::max(H - top - bottom, 10.0);
    if (equalAspect) {
      const double k = std::max((u1 - u0) / aw, (v1 - v0) / ah);
      g.bw = (u1 - u0) / k;
      g.bh = (v1 - v0) / k;
    } else {
      g.bw = aw;
      g.bh = ah;
    }
    g.left = left;
    g.right = right;
    g.bx0 = left + 0.5 * (aw - g.bw);
    g.by0 = bottom + 0.5 * (ah - g.bh);
    // Only the final layout's choice is the figure's (SharedTicks records every choice).
    if (ticks != nullptr && pass == 1) {
      g.uTicks = ticks->choose(u0, u1, g.bw, angles[0], width, 2 * gap);
      g.vTicks = ticks->choose(v0, v1, g.bh, angles[1], height, labelHeight);
    } else {
      g.uTicks = chooseTicks(u0, u1, g.bw, angles[0], width, 2 * gap);
      g.vTicks = chooseTicks(v0, v1, g.bh, angles[1], height, labelHeight);
    }
    g.vLabelWidth = 0;
    for (const std::string& s : g.vTicks.labels) g.vLabelWidth = std::max(g.vLabelWidth, width(s));
  }
  return g;
}

/// Where a small label goes beside a disc of `radius` pixels at `centre`: the first of eight
/// places around it (up-right first) that lies inside the frame and clear of everything placed
/// and of every curve; else the first clear of what is placed; else up-right. Returns its box.
PixelBox placeBeside(const Vec2& centre, double radius, const std::array<double, 2>& extent,
                     const InkMap& ink, double gap) {
  const double d = radius + 0.75 * gap;  // clear of its own disc by more than the test asks
  const double w = extent[0], h = extent[1];
  const std::array<Vec2, 8> centres{Vec2(d + 0.5 * w, d + 0.5 * h),
                                    Vec2(-d - 0.5 * w, d + 0.5 * h),
                                    Vec2(d + 0.5 * w, -d - 0.5 * h),
                                    Vec2(-d - 0.5 * w, -d - 0.5 * h),
                                    Vec2(d + 0.5 * w, 0),
                                    Vec2(-d - 0.5 * w, 0),
                                    Vec2(0, d + 0.5 * h),
                                    Vec2(0, -d - 0.5 * h)};
  for (int relaxed = 0; relaxed < 2; ++relaxed)
    for (const Vec2& offset : centres) {
      const PixelBox box = PixelBox::centredOn(centre + offset, w, h);
      if (!ink.area().holds(box, 0.5 * gap) || ink.meetsPlaced(box, 0.5 * gap)) continue;
      if (relaxed == 0 && ink.inkIn(box)) continue;
      return box;
    }
  return PixelBox::centredOn(centre + centres[0], w, h);
}

/// The contour panel's drawing: the plan of its levels, its frame laid out for what stands above
/// and beside it, the curves and their ink, the discs and labels placed where nothing is, the
/// heading and key above the frame.
void drawLevelCurves(PanelCanvas& canvas, const Panel& panel, const Scene& scene,
                     const Figure& fig) {
  const FigureStyle& style = canvas.style();
  const Plane& p = fig.plane().plane;
  const Parametrisation& c = *scene.parametrisation;
  const std::vector<double> levels = panel.numbers("levels", kContourDefaultLevels);
  const bool lengthsMeet = threeLengths(panel);
  const double u0 = p.uRange[0], u1 = p.uRange[1], v0 = p.vRange[0], v1 = p.vRange[1];
  const TextStyle label{style.labelFont()}, heading{style.headingFont()};
  const double labelHeight = measureText("0", label)[1];
  const double headingHeight = measureText("0", heading)[1];
  const double gap = style.gap();
  const double W = canvas.width(), H = canvas.height();
  // Between the heading and the key: room for a superscript of the key's first row (×10¹⁵).
  const double headingGap = 0.5 * gap + 0.25 * labelHeight;

  const LevelPlan plan = planLevels(panel, fig, *scene.mechanism);

  // Where the three lengths meet: each point is an orientation with all three lengths, named by
  // its number among `loci fk`'s modes.
  std::vector<Vec2> meet;
  std::vector<int> modeNumbers;
  if (lengthsMeet) {
    const Vec3 lengths(levels[0], levels[1], levels[2]);
    meet = lengthCommonPoints(fig.plane(), scene.manipulator, c, lengths);
    // Within the domain: outside a rotation vector's disc a point repeats one inside it.
    std::erase_if(meet, [&](const Vec2& uv) { return !p.contains(uv[0], uv[1]); });
    std::vector<AssemblyMode> modes;
    try {
      modes = forwardPosition(scene.manipulator, lengths);
    } catch (const std::runtime_error&) {  // a continuum: no mode numbers to give
    }
    for (const Vec2& uv : meet) {
      const Mat3 r = c.orientation(radians(p.angles(uv[0], uv[1]))).rotation;
      int number = 0;
      for (std::size_t k = 0; k < modes.size(); ++k)
        if (Eigen::AngleAxisd(r.transpose() * modes[k].rotation).angle() < 1e-6)
          number = static_cast<int>(k) + 1;
      modeNumbers.push_back(number);
    }
  }

  const PanelOverlays overlays = panelOverlays(panel, scene);
  const std::vector<std::string> markLabels = panel.texts(kMarkLabelsKey.key, {});

  // The discs drawn over the curves, in plane coordinates, with their radii in pixels.
  const double meetRadius = 0.6 * labelHeight, overlayRadius = 0.45 * labelHeight;
  struct Disc {
    Vec2 uv;
    double radius;  ///< its outer rim's, pixels
  };
  std::vector<Disc> discs;
  for (const Vec2& uv : meet) discs.push_back({uv, 1.4 * meetRadius});
  // Zeros without a sign change: the manipulator's (in the loci's blue) and the angles' (grey).
  const bool loci = !lengthsMeet && describe(panel.fields[0]).signedAboutZero &&
                    std::find(levels.begin(), levels.end(), 0.0) != levels.end();
  const Field own = panel.fields[0];
  const std::vector<Vec2> touched = loci ? touchPointsOf(own, fig, false) : std::vector<Vec2>{};
  const std::vector<Vec2> touchedAngles =
      loci ? touchPointsOf(own, fig, true) : std::vector<Vec2>{};
  // A family with working modes: its type I points in a type II panel, as rings about them.
  const std::vector<Vec2> touchedTypeI =
      loci && own != Field::DetC && hasField(*scene.mechanism, Field::Reach)
          ? touchPointsOf(Field::DetC, fig, false)
          : std::vector<Vec2>{};
  for (const std::vector<Vec2>* set : {&touched, &touchedAngles})
    for (const Vec2& uv : *set) discs.push_back({uv, 1.4 * overlayRadius});
  for (const Vec2& uv : touchedTypeI) discs.push_back({uv, 1.9 * overlayRadius});
  // Lines along which they touch zero: the manipulator's, and the angles'.
  const std::vector<std::vector<Vec2>> touchLines =
      loci ? touchCurvesOf(own, fig, false) : std::vector<std::vector<Vec2>>{};
  const std::vector<std::vector<Vec2>> touchLinesAngles =
      loci ? touchCurvesOf(own, fig, true) : std::vector<std::vector<Vec2>>{};
  for (const PoseCrossing& x : overlays.crossings)
    discs.push_back(
        {Vec2(x.coordinates[p.uAxis()], x.coordinates[p.vAxis()]), 1.4 * overlayRadius});
  for (const PoseVector& q : overlays.marks)
    discs.push_back({Vec2(q[p.uAxis()], q[p.vAxis()]), 1.3 * overlayRadius});

  // The edge of the rotation vector's disc, where it runs inside the box: pieces of the circle
  // between its crossings of the box's edges (none when the box lies inside the disc).
  std::vector<std::vector<Vec2>> circle;
  if (p.discRadiusDeg > 0) {
    constexpr int kSegments = 1440;
    std::vector<Vec2> piece;
    const auto inBox = [&](const Vec2& uv) {
      return uv[0] >= u0 && uv[0] <= u1 && uv[1] >= v0 && uv[1] <= v1;
    };
    for (int n = 0; n <= kSegments; ++n) {
      const double a = 2 * M_PI * n / kSegments;
      const Vec2 uv(p.discRadiusDeg * std::cos(a), p.discRadiusDeg * std::sin(a));
      if (inBox(uv)) {
        piece.push_back(uv);
      } else if (!piece.empty()) {
        circle.push_back(std::move(piece));
        piece.clear();
      }
    }
    if (!piece.empty()) circle.push_back(std::move(piece));
    std::erase_if(circle, [](const std::vector<Vec2>& c) { return c.size() < 2; });
  }
  const bool circleDrawn = !circle.empty();
  // Poses out of reach, shaded under the curves.
  const vtkSmartPointer<vtkPolyData> unreached = outOfReachRegion(fig, *scene.mechanism);
  const bool reachShaded = unreached->GetNumberOfCells() > 0;

  // The key: the curve families that have ink of their own (decided on the ink map below), the
  // meeting points, the path, the marks, then what the picture alone cannot say.
  const std::vector<std::string> statements = contourStatements(panel, scene, fig);
  const auto keyEntries = [&](const std::vector<bool>& inked) {
    std::vector<KeyEntry> key;
    for (std::size_t n = 0; n < plan.families.size(); ++n)
      if (!plan.families[n].keyText.empty() && inked[n])
        key.push_back({plan.families[n].keyText, plan.families[n].colour});
    const auto touchKey = [&](const std::vector<Vec2>& points, Field factor, const double* rgb) {
      if (points.empty()) return;
      key.push_back({"● " + fieldLabel(factor, *scene.mechanism) +
                         " = 0 without a sign change: " + std::to_string(points.size()) +
                         (points.size() == 1 ? " point" : " points"),
                     {rgb[0], rgb[1], rgb[2]}});
    };
    const FieldDescriptor& drawnField = describe(panel.fields[0]);
    touchKey(touched, drawnField.zeroSetFactors ? (*drawnField.zeroSetFactors)[0] : panel.fields[0],
             panel.fields[0] == Field::DetC ? kTypeIColour : kBlue);
    touchKey(touchedAngles, Field::DetE, kGrey);
    const auto touchLineKey = [&](const std::vector<std::vector<Vec2>>& lines, Field factor,
                                  const double* rgb) {
      if (lines.empty()) return;
      key.push_back(
          {"┅ " + fieldLabel(factor, *scene.mechanism) + " = 0 without a sign change, along a line",
           {rgb[0], rgb[1], rgb[2]}});
    };
    touchLineKey(touchLines,
                 drawnField.zeroSetFactors ? (*drawnField.zeroSetFactors)[0] : panel.fields[0],
                 panel.fields[0] == Field::DetC ? kTypeIColour : kBlue);
    touchLineKey(touchLinesAngles, Field::DetE, kGrey);
    if (!touchedTypeI.empty())
      key.push_back(
          {"◯ det C = 0 without a sign change (type I): " + std::to_string(touchedTypeI.size()) +
               (touchedTypeI.size() == 1 ? " point" : " points"),
           {kTypeIColour[0], kTypeIColour[1], kTypeIColour[2]}});
    if (reachShaded)
      key.push_back({"■ out of reach: a leg cannot close (no working mode reaches these poses)",
                     {kGrey[0], kGrey[1], kGrey[2]}});
    if (lengthsMeet)
      key.push_back({"● where all three meet: " + std::to_string(meet.size()) +
                     (meet.size() == 1 ? " orientation" : " orientations") +
                     " with these lengths in the plane (loci fk's mode numbers)"});
    if (!overlays.path.empty()) {
      char span[96];
      std::snprintf(span, sizeof span, "━ the path, t from %.4g to %.4g", overlays.path.front().t,
                    overlays.path.back().t);
      key.push_back({span});
      if (overlays.crossings.empty())
        key.push_back({"the path does not cross det D_{ω} = 0", {0, 0, 0}, true});
      else
        key.push_back({std::string(typeIAmong(overlays.crossings)
                                       ? "● where it crosses det D_{ω} = 0 or meets det C = 0: "
                                       : "● where it crosses det D_{ω} = 0: ") +
                       crossingTimes(overlays.crossings)});
    }
    for (std::size_t n = 0; n < overlays.marks.size(); ++n)
      key.push_back({"○ " + (n < markLabels.size() ? markLabels[n] : std::to_string(n + 1)) + ": " +
                     poseText(overlays.marks[n], scene.coordinates())});
    if (circleDrawn)
      key.push_back({"━ |r| = " + formatNumber(c.ballRadiusDeg(), "%g") +
                         "°: the ball of rotation vectors ends here",
                     {kDiscEdge[0], kDiscEdge[1], kDiscEdge[2]}});
    for (const std::string& s : statements) key.push_back({s, {0, 0, 0}, true});
    return key;
  };

  // Lay the plot out twice: for the key as it would be with every family, then for the key of
  // the families the first layout shows to have ink of their own; and a third time if, in
  // the second layout, which families have ink changed (the key names what the drawn frame
  // shows).
  const std::string uTitle = coordinateAxisLabel(scene.coordinates(), p.uAxis());
  const std::string vTitle = coordinateAxisLabel(scene.coordinates(), p.vAxis());
  std::vector<bool> inked(plan.families.size(), true);
  std::vector<KeyRow> keyRows;
  PlotGeometry g;
  std::array<double, 2> outset{0, 0};  // discs beyond the frame's left and bottom edges
  double outsetTop = 0;
  std::unique_ptr<InkMap> ink;
  double k = 1, sy = 1;
  const auto toPixels = [&](double u, double v) {
    return Vec2(g.bx0 + (u - u0) / k, g.by0 + (v - v0) * sy / k);
  };
  // How far the discs reach beyond the frame's left, bottom and top edges (pixels, ≥ 0).
  const auto overhangs = [&] {
    std::array<double, 3> over{0, 0, 0};
    for (const Disc& disc : discs) {
      const Vec2 px = toPixels(disc.uv[0], disc.uv[1]);
      over[0] = std::max(over[0], disc.radius - (px[0] - g.bx0));
      over[1] = std::max(over[1], disc.radius - (px[1] - g.by0));
      over[2] = std::max(over[2], disc.radius - (g.by0 + g.bh - px[1]));
    }
    return over;
  };
  // The key above the frame, in rows as wide as the panel allows about the frame's centre;
  // or, where that leaves the frame a side 10 % the shorter (a wide panel, a long key), in a
  // column right of it, its width the widest entry's (at most 45 % of the panel's).
  const double headingBand = gap + headingHeight + headingGap;
  const auto keyAbove = [&](const std::vector<KeyEntry>& entries) {
    const double centre = g.bw > 0 ? g.bx0 + 0.5 * g.bw : 0.5 * W;
    const double room = std::max(2 * std::min(centre, W - centre) - 4 * gap, 10.0);
    return flowKey(entries, label, room, 3 * gap);
  };
  // Ticks at angles' steps for angles, decimal ones for lengths; equal aspect only where both
  // axes share a unit (one degree, or one mm, the same length on both).
  const std::vector<Quantity> coordinates = scene.coordinates();
  const std::array<bool, 2> angles{coordinates[p.uAxis()].unit == Unit::Degree,
                                   coordinates[p.vAxis()].unit == Unit::Degree};
  const bool equalAspect = scene.equalAspect && angles[0] == angles[1];
  double column = 0;  // the key's column, when it stands beside the frame
  {
    const std::vector<KeyEntry> entries = keyEntries(inked);
    const std::vector<KeyRow> above = keyAbove(entries);
    const PlotGeometry overKey = layoutPlot(
        p, equalAspect, angles, W, H, headingBand + keyHeight(above.size(), labelHeight) + 2 * gap,
        outset, style, nullptr);
    double widest = 0;
    for (const KeyEntry& e : entries)
      if (!e.statement) widest = std::max(widest, measureText(e.text, label)[0]);
    const double width = std::min(widest + 3 * gap, 0.45 * W);
    const PlotGeometry besideKey = layoutPlot(p, equalAspect, angles, W - width, H,
                                              headingBand + 2 * gap, outset, style, nullptr);
    // Only a column that fits between the frame's top and the panel's bottom, with room for
    // marks over the frame's top edge, which the layout passes may move it down by.
    const double columnHeight =
        keyHeight(flowKey(entries, label, width - 3 * gap, 3 * gap).size(), labelHeight);
    if (std::min(besideKey.bw, besideKey.bh) > 1.1 * std::min(overKey.bw, overKey.bh) &&
        columnHeight <= besideKey.by0 + besideKey.bh - 4 * gap)
      column = width;
  }
  std::vector<bool> flowedFrom;  // the ink decision the key was flowed from
  // Only the last layout's tick choices are the figure's: a pass after another puts the
  // figure's record back as it was before it.
  const SharedTicks ticksBefore = canvas.ticks();
  for (int pass = 0; pass < 3; ++pass) {
    if (pass == 2 && inked == flowedFrom) break;
    if (pass == 2) canvas.ticks() = ticksBefore;
    flowedFrom = inked;
    keyRows = column > 0 ? flowKey(keyEntries(inked), label, column - 3 * gap, 3 * gap)
                         : keyAbove(keyEntries(inked));
    const double top = headingBand + (column > 0 ? 0.0 : keyHeight(keyRows.size(), labelHeight)) +
                       2 * gap + outsetTop;
    g = layoutPlot(p, equalAspect, angles, W - column, H, top, outset, style,
                   pass >= 1 ? &canvas.ticks() : nullptr);
    // Beside its key, the frame and the key's column centred together.
    if (column > 0)
      g.bx0 = std::max(g.left, 0.5 * (W - (g.left + g.bw + g.right + column)) + g.left);
    k = (u1 - u0) / g.bw;
    sy = g.bh * k / (v1 - v0);
    // The ink of every family at this layout.
    ink.reset();  // one map at a time (estimateBytes counts one)
    ink = std::make_unique<InkMap>(g.box(), style.frame());
    for (std::size_t n = 0; n < plan.families.size(); ++n) {
      vtkPolyData* data = plan.families[n].curves;
      vtkNew<vtkIdList> ids;
      vtkCellArray* cells = data->GetLines();
      for (cells->InitTraversal(); cells->GetNextCell(ids);) {
        std::vector<Vec2> line;
        for (vtkIdType q = 0; q < ids->GetNumberOfIds(); ++q) {
          double x[3];
          data->GetPoint(ids->GetId(q), x);
          line.push_back(toPixels(x[0], x[1]));
        }
        ink->addPolyline(line, 0.5 * style.line(), static_cast<int>(n));
      }
    }
    // Drawn over the curves, and ink all the same: the path and the disc's circle.
    std::vector<Vec2> pathPixels;
    for (const PoseRow& row : overlays.path)
      pathPixels.push_back(toPixels(row.coordinates[p.uAxis()], row.coordinates[p.vAxis()]));
    ink->addPolyline(pathPixels, 0.65 * style.line(), kOverlayInk);
    for (const std::vector<Vec2>& piece : circle) {
      std::vector<Vec2> pixels;
      for (const Vec2& uv : piece) pixels.push_back(toPixels(uv[0], uv[1]));
      ink->addPolyline(pixels, 0.5 * style.frame(), kOverlayInk);
    }
    for (std::size_t n = 0; n < plan.families.size(); ++n)
      inked[n] = static_cast<double>(ink->ownPixels(static_cast<int>(n), 0.5 * style.line())) >=
                 kOwnInkLength * style.scale * style.line();
    // Discs over the frame's edges push the tick labels (and the key) out by what overhangs.
    if (pass == 0) {
      const std::array<double, 3> over = overhangs();
      outset = {over[0], over[1]};
      outsetTop = over[2];
    }
  }
  // A key above the frame more than half the frame's height leaves the plot little of its
  // panel: say so.
  if (column == 0 && keyHeight(keyRows.size(), labelHeight) > 0.5 * g.bh) {
    char sentence[220];
    std::snprintf(sentence, sizeof sentence,
                  "its key (%zu rows) is more than half as tall as its plot, which is drawn "
                  "%.0f x %.0f pixels: a taller figure, or fewer levels or marks, would give the "
                  "plot room",
                  keyRows.size(), g.bw, g.bh);
    canvas.say(sentence);
  }
  // What overhangs at the final layout (at most what was reserved, up to the layout's change).
  const std::array<double, 3> over = overhangs();
  const std::array<double, 2> overhang{over[0], over[1]};
  const double overhangTop = over[2];

  // World: x = u, y = v · sy (sy = 1 at equal aspect), k degrees of u per pixel.
  const auto at = [&](double u, double v) { return Vec3(u, v * sy, 0); };
  vtkRenderer* r = canvas.addRenderer(0, 0, W, H);
  if (reachShaded) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(unreached);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> shade;
    shade->SetMapper(mapper);
    shade->GetProperty()->SetColor(kOutOfReach[0], kOutOfReach[1], kOutOfReach[2]);
    shade->GetProperty()->LightingOff();
    shade->SetScale(1, sy, 1);
    shade->SetPosition(0, 0, -0.2);
    r->AddActor(shade);
  }
  for (const CurveFamily& family : plan.families) {
    auto actor = curveActor(thinnedForDrawing(family.curves, 1.5 * k, sy), family.colour.data(),
                            style.line());
    actor->SetScale(1, sy, 1);
    canvas.noteCurves(actor, family.curves);
    r->AddActor(actor);
  }

  // The edge of the rotation vector's ball, where it runs inside the frame.
  if (circleDrawn) {
    Lines edge;
    for (const std::vector<Vec2>& piece : circle)
      for (std::size_t n = 1; n < piece.size(); ++n)
        edge.add(at(piece[n - 1][0], piece[n - 1][1]), at(piece[n][0], piece[n][1]));
    r->AddActor(edge.actor(kDiscEdge, style.frame()));
  }

  // The frame, inward ticks, tick labels and axis titles; tick labels clear of discs over the
  // frame's edges.
  const double tick = style.tick() * k;
  Lines frame;
  frame.add(at(u0, v0), at(u1, v0));
  frame.add(at(u1, v0), at(u1, v1));
  frame.add(at(u1, v1), at(u0, v1));
  frame.add(at(u0, v1), at(u0, v0));
  for (std::size_t n = 0; n < g.uTicks.values.size(); ++n) {
    const double u = g.uTicks.values[n];
    frame.add(at(u, v0), at(u, v0) + Vec3(0, tick, 0));
    frame.add(at(u, v1), at(u, v1) - Vec3(0, tick, 0));
    addText(r, g.uTicks.labels[n], label, Anchor::inWorld(at(u, v0)), VTK_TEXT_CENTERED,
            VTK_TEXT_TOP, 0, -gap - overhang[1]);
  }
  // The bottom-left corner's two labels, the first of each axis, would meet when they are wide
  // ("−180" under and beside the corner): the left axis's is then left out (its other labels
  // give its scale), so that neither prints over the other.
  const auto cornerLabelsMeet = [&] {
    if (g.uTicks.values.empty() || g.vTicks.values.empty() || g.uTicks.values[0] != u0 ||
        g.vTicks.values[0] != v0)
      return false;
    const double uw = measureText(g.uTicks.labels[0], label)[0];
    const double vw = measureText(g.vTicks.labels[0], label)[0];
    const PixelBox under{g.bx0 - 0.5 * uw, g.by0 - gap - overhang[1] - labelHeight,
                         g.bx0 + 0.5 * uw, g.by0 - gap - overhang[1]};
    const PixelBox beside{g.bx0 - gap - overhang[0] - vw, g.by0 - 0.5 * labelHeight,
                          g.bx0 - gap - overhang[0], g.by0 + 0.5 * labelHeight};
    return under.overlaps(beside);
  };
  const bool skipCorner = cornerLabelsMeet();
  for (std::size_t n = 0; n < g.vTicks.values.size(); ++n) {
    const double v = g.vTicks.values[n];
    frame.add(at(u0, v), at(u0, v) + Vec3(tick, 0, 0));
    frame.add(at(u1, v), at(u1, v) - Vec3(tick, 0, 0));
    if (n == 0 && skipCorner) continue;
    addText(r, g.vTicks.labels[n], label, Anchor::inWorld(at(u0, v)), VTK_TEXT_RIGHT,
            VTK_TEXT_CENTERED, -gap - overhang[0], 0);
  }
  const vtkSmartPointer<vtkActor> frameActor = frame.actor(kBlack, style.frame());
  canvas.noteFrame(frameActor);
  r->AddActor(frameActor);
  addText(r, uTitle, heading, Anchor::inWorld(at(0.5 * (u0 + u1), v0)), VTK_TEXT_CENTERED,
          VTK_TEXT_TOP, 0, -(3 * gap + labelHeight + overhang[1]));
  addText(r, vTitle, heading, Anchor::inWorld(at(u0, 0.5 * (v0 + v1))), VTK_TEXT_CENTERED,
          VTK_TEXT_BOTTOM, -(3 * gap + g.vLabelWidth + overhang[0]), 0, 90);

  // The discs: the meeting points (black with a white rim), the path's crossings (likewise,
  // smaller) and the marks (rings), each taking its place on the ink map.
  for (const Disc& disc : discs)
    ink->occupy(
        PixelBox::centredOn(toPixels(disc.uv[0], disc.uv[1]), 2 * disc.radius, 2 * disc.radius));
  // The lines of zeros without a sign change: dashed, a little wider than the curves.
  for (const auto& [lines, rgb] :
       {std::pair{&touchLines, panel.fields[0] == Field::DetC ? kTypeIColour : kBlue},
        {&touchLinesAngles, kGrey}}) {
    if (lines->empty()) continue;
    Lines dashes;
    const double dash = 6 * style.scale * k;  // world units (degrees of u) of 6 pixels
    for (const std::vector<Vec2>& line : *lines) {
      double along = 0;  // the distance walked from the line's start, in world units
      for (std::size_t n = 1; n < line.size(); ++n) {
        const Vec2 a = line[n - 1], b = line[n];
        const double length = std::hypot(b[0] - a[0], (b[1] - a[1]) * sy);
        // Cut the segment where the dashes change, and draw the even dashes' pieces.
        double t = 0;
        while (t < 1 && length > 0) {
          const double position = along + t * length;
          const double dashEnd = (std::floor(position / dash) + 1) * dash;
          const double next = std::min(1.0, (dashEnd - along) / length);
          if (static_cast<long>(std::floor(position / dash)) % 2 == 0) {
            const Vec2 from = a + t * (b - a), to = a + next * (b - a);
            dashes.add(at(from[0], from[1]) + Vec3(0, 0, 0.05),
                       at(to[0], to[1]) + Vec3(0, 0, 0.05));
          }
          t = next > t ? next : 1;
        }
        along += length;
      }
    }
    r->AddActor(dashes.actor(rgb, 1.5 * style.line()));
  }
  if (!touchedTypeI.empty()) {  // rings in type I's colour, under the type II discs
    std::vector<Vec3> centres;
    for (const Vec2& uv : touchedTypeI) centres.push_back(at(uv[0], uv[1]));
    r->AddActor(
        discsActor(centres, 1.9 * overlayRadius * k, 1.9 * overlayRadius * k, kWhite, 0.05));
    r->AddActor(
        discsActor(centres, 1.6 * overlayRadius * k, 1.6 * overlayRadius * k, kTypeIColour, 0.07));
    r->AddActor(
        discsActor(centres, 1.25 * overlayRadius * k, 1.25 * overlayRadius * k, kWhite, 0.09));
  }
  for (const auto& [set, rgb] :
       {std::pair{&touched, panel.fields[0] == Field::DetC ? kTypeIColour : kBlue},
        {&touchedAngles, kGrey}}) {
    if (set->empty()) continue;
    std::vector<Vec3> centres;
    for (const Vec2& uv : *set) centres.push_back(at(uv[0], uv[1]));
    r->AddActor(discsActor(centres, 1.4 * overlayRadius * k, 1.4 * overlayRadius * k, kWhite, 0.1));
    r->AddActor(discsActor(centres, overlayRadius * k, overlayRadius * k, rgb, 0.2));
  }
  if (!meet.empty()) {
    std::vector<Vec3> centres;
    for (const Vec2& uv : meet) centres.push_back(at(uv[0], uv[1]));
    r->AddActor(discsActor(centres, 1.4 * meetRadius * k, 1.4 * meetRadius * k, kWhite, 0.1));
    r->AddActor(discsActor(centres, meetRadius * k, meetRadius * k, kBlack, 0.2));
  }
  if (!overlays.path.empty()) {
    Lines line;
    for (std::size_t n = 0; n + 1 < overlays.path.size(); ++n) {
      const PoseVector& a = overlays.path[n].coordinates;
      const PoseVector& b = overlays.path[n + 1].coordinates;
      line.add(at(a[p.uAxis()], a[p.vAxis()]) + Vec3(0, 0, 0.3),
               at(b[p.uAxis()], b[p.vAxis()]) + Vec3(0, 0, 0.3));
    }
    r->AddActor(line.actor(kBlack, 1.3 * style.line()));
    std::vector<Vec3> centres;
    for (const PoseCrossing& x : overlays.crossings)
      centres.push_back(at(x.coordinates[p.uAxis()], x.coordinates[p.vAxis()]));
    r->AddActor(discsActor(centres, 1.4 * overlayRadius * k, 1.4 * overlayRadius * k, kWhite, 0.4));
    r->AddActor(discsActor(centres, overlayRadius * k, overlayRadius * k, kBlack, 0.5));
  }
  {
    std::vector<Vec3> marks;
    for (const PoseVector& q : overlays.marks) marks.push_back(at(q[p.uAxis()], q[p.vAxis()]));
    r->AddActor(discsActor(marks, 1.3 * overlayRadius * k, 1.3 * overlayRadius * k, kBlack, 0.6));
    r->AddActor(discsActor(marks, 0.7 * overlayRadius * k, 0.7 * overlayRadius * k, kWhite, 0.7));
  }

  // Labels on boxes: the boxes here, their glyphs in a layer over them (text.hpp).
  vtkRenderer* glyphs = canvas.addOverlay(r);

  // Small labels beside their discs, where nothing else is: the meeting points' mode numbers,
  // then the marks' numbers (or labels).
  const TextStyle small{style.labelFont(), false, kBlack, true};
  const auto besideDisc = [&](const std::string& text, const Vec2& uv, double radius) {
    const PixelBox box =
        placeBeside(toPixels(uv[0], uv[1]), radius, measureText(text, small), *ink, gap);
    ink->occupy(box);
    const Vec2 centre(0.5 * (box.x0 + box.x1), 0.5 * (box.y0 + box.y1));
    addText(r, text, small,
            Anchor::inWorld(at(u0 + (centre[0] - g.bx0) * k, v0 + (centre[1] - g.by0) * k / sy)),
            VTK_TEXT_CENTERED, VTK_TEXT_CENTERED, 0, 0, 0, glyphs);
  };
  for (std::size_t n = 0; n < meet.size(); ++n)
    if (modeNumbers[n] > 0) besideDisc(std::to_string(modeNumbers[n]), meet[n], 1.4 * meetRadius);
  for (std::size_t n = 0; n < overlays.marks.size(); ++n) {
    const PoseVector& q = overlays.marks[n];
    besideDisc(n < markLabels.size() ? markLabels[n] : std::to_string(n + 1),
               Vec2(q[p.uAxis()], q[p.vAxis()]), 1.3 * overlayRadius);
  }

  // Several levels: each labelled on one of its curves, in its colour, where the label is inside
  // the frame, clear of every other curve and of everything placed.
  if (levels.size() > 1 && !lengthsMeet) {
    const ValuesText values = valuesText(*scene.mechanism, panel.fields[0], levels);
    for (std::size_t n = 0; n < plan.families.size(); ++n) {
      const CurveFamily& family = plan.families[n];
      if (!family.labelled) continue;
      const std::string& text = values.values[family.level];
      const std::array<double, 2> extent = measureText(text, label);
      for (const Vec2& uv : labelCandidates(family.curves)) {
        const PixelBox box = PixelBox::centredOn(toPixels(uv[0], uv[1]), extent[0], extent[1]);
        if (!ink->area().holds(box, gap) || ink->meetsPlaced(box, gap) ||
            ink->inkIn(box, static_cast<int>(n)))
          continue;
        ink->occupy(box);
        const TextStyle inLine{style.labelFont(), false, family.colour.data(), true};
        addText(r, text, inLine, Anchor::inWorld(at(uv[0], uv[1])), VTK_TEXT_CENTERED,
                VTK_TEXT_CENTERED, 0, 0, 0, glyphs);
        break;
      }
    }
  }

  // Heading and key, centred over the frame and standing on it (the frame may sit lower than
  // the panel's top when equal aspect leaves room), above any disc over its top edge.
  const Vec3 frameTop = at(0.5 * (u0 + u1), v1);
  const double keyBottom = 2 * gap + overhangTop;
  if (column > 0) {
    // The key's column: its rows left-aligned right of the frame's margin, from its top down.
    addText(r, plan.heading, heading, Anchor::inWorld(frameTop), VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM,
            0, keyBottom);
    const double keyHigh = keyHeight(keyRows.size(), labelHeight);
    drawKey(r, keyRows, label, Anchor::inWorld(at(u1, v1)), -keyHigh, g.right + gap);
  } else {
    addText(r, plan.heading, heading, Anchor::inWorld(frameTop), VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM,
            0, keyBottom + keyHeight(keyRows.size(), labelHeight) + headingGap);
    drawKey(r, keyRows, label, Anchor::inWorld(frameTop), keyBottom);
  }

  // Parallel projection: the frame at its pixel box.
  vtkCamera* camera = r->GetActiveCamera();
  camera->ParallelProjectionOn();
  const double fx = u0 + (0.5 * W - g.bx0) * k, fy = v0 * sy + (0.5 * H - g.by0) * k;
  const double span = std::max(u1 - u0, (v1 - v0) * sy);
  camera->SetFocalPoint(fx, fy, 0);
  camera->SetPosition(fx, fy, 10 * span);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(0.5 * H * k);
  r->ResetCameraClippingRange(fx - W * k, fx + W * k, fy - H * k, fy + H * k, -span, span);
}

class ContourPanel final : public PanelKind {
 public:
  const PanelDeclaration& declaration() const override { return contourDeclaration(); }

  std::vector<CurveRequest> curves(const Panel& panel) const override { return drawnCurves(panel); }

  /// Its ink map (figure/ink_map.hpp): a byte a pixel of its plot, at most the figure's.
  double estimateBytes(const Panel&, double, double pixels) const override { return pixels; }

  std::string titlePhrase(const Panel& panel, const Mechanism& mechanism) const override {
    const Field f = panel.fields[0];
    const std::vector<double> levels = panel.numbers("levels", kContourDefaultLevels);
    if (threeLengths(panel)) {
      std::string phrase;
      for (const auto& [field, level] : drawnCurves(panel))
        phrase += (phrase.empty() ? "" : ", ") + levelsText(mechanism, field, {level});
      return "level curves " + phrase + " and where they meet";
    }
    if (describe(f).zeroSetFactors && levels.size() == 1 && levels[0] == 0)
      return "the singularity loci " + fieldLabel(f, mechanism) + " = 0";
    return "level curves " + levelsText(mechanism, f, levels);
  }

  std::vector<std::string> statements(const Panel& panel, const Scene& scene,
                                      const Figure& figure) const override {
    return contourStatements(panel, scene, figure);
  }

  void draw(PanelCanvas& canvas, const Panel& panel, const Scene& scene,
            const Figure& figure) const override {
    drawLevelCurves(canvas, panel, scene, figure);
  }
};

}  // namespace

const PanelKind& contourPanelKind() {
  static const ContourPanel kind;
  return kind;
}

}  // namespace loci
