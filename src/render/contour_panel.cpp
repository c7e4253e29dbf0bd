/// @file contour_panel.cpp
/// @brief The `contour` panel kind: the level curves of one field in the plane, refined onto
/// the exact curves, in a frame at equal aspect (or free) with margins measured for its labels.
/// det D = 0 is drawn as its factors' zero sets: the manipulator's (det D_ω = 0, blue) and the
/// parametrisation's (det E = 0, grey). Several levels get in-line labels, in colours apart from
/// those of the actuator lengths. A level the field never reaches is said in the panel.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "fields/common_points.hpp"
#include "fields/refine.hpp"
#include "figure/panel_declarations.hpp"
#include "figure/statements.hpp"
#include "figure/ticks.hpp"
#include "figure/titles.hpp"
#include "kinematics/forward_position.hpp"
#include "render/drawing.hpp"
#include "render/figure.hpp"
#include "render/overlays.hpp"
#include "render/panel_canvas.hpp"
#include "render/text.hpp"

namespace loci {
namespace {

const std::vector<double> kDefaultLevels{0.0};

/// fields = ["L1", "L2", "L3"] with one level each: the three length level curves and where they
/// meet, the forward-kinematics solutions in the plane.
bool threeLengths(const Panel& panel) {
  return panel.fields == std::vector<Field>{Field::L1, Field::L2, Field::L3};
}

/// The (field, level) pairs drawn: the one field at each level, or each length at its own.
std::vector<CurveRequest> drawnCurves(const Panel& panel) {
  const std::vector<double> levels = panel.numbers("levels", kDefaultLevels);
  std::vector<CurveRequest> wanted;
  for (std::size_t n = 0; n < levels.size(); ++n)
    wanted.push_back({threeLengths(panel) ? panel.fields[n] : panel.fields[0], levels[n]});
  return wanted;
}

/// Several levels: a ramp from dark purple to reddish purple, away from the blue, vermillion
/// and green of the actuator lengths and from the grey of the parametrisation's lines.
void levelColour(std::size_t k, std::size_t count, double rgb[3]) {
  constexpr double dark[3] = {0.22, 0.0, 0.33}, light[3] = {0.85, 0.37, 0.63};
  const double t = count <= 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(count - 1);
  for (int c = 0; c < 3; ++c) rgb[c] = dark[c] + t * (light[c] - dark[c]);
}

/// The sentences a contour panel says, in markup.
std::vector<std::string> contourStatements(const Panel& panel, const Scene& scene,
                                           const Figure& fig) {
  std::vector<std::string> said;
  for (const auto& [f, level] : drawnCurves(panel)) {
    if (level == 0) {
      if (const auto s = zeroEverywhereStatement(f, fig.plane(), scene.manipulator)) {
        said.push_back(*s);
        continue;
      }
      // det D = 0 is drawn as its factors' zero sets: say when the manipulator's is empty
      // because its determinant vanishes everywhere.
      if (const auto& factors = describe(f).zeroSetFactors)
        if (const auto s = zeroEverywhereStatement((*factors)[0], fig.plane(), scene.manipulator)) {
          said.push_back(*s);
          continue;
        }
    }
    if (const auto s = unreachedLevelStatement(f, level, fig.plane())) said.push_back(*s);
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

void drawLevelCurves(PanelCanvas& canvas, const Panel& panel, const Scene& scene,
                     const Figure& fig) {
  const FigureStyle& style = canvas.style();
  const Plane& p = fig.plane().plane;
  const Parametrisation& c = *scene.parametrisation;
  const std::vector<double> levels = panel.numbers("levels", kDefaultLevels);
  const std::vector<CurveRequest> drawn = drawnCurves(panel);
  const bool lengthsMeet = threeLengths(panel);
  const Field f = panel.fields[0];
  const FieldDescriptor& d = describe(f);
  const double u0 = p.uRange[0], u1 = p.uRange[1], v0 = p.vRange[0], v1 = p.vRange[1];
  const TextStyle label{style.labelFont()}, heading{style.headingFont()};
  const double labelHeight = measureText("0", label)[1];
  const double headingHeight = measureText("0", heading)[1];
  const double gap = style.gap();

  // The curves, by level: the manipulator's (representation 0) and the parametrisation's (1).
  struct LevelCurves {
    vtkSmartPointer<vtkPolyData> own, angles;
  };
  std::vector<LevelCurves> curves;
  for (const auto& [field, level] : drawn)
    curves.push_back(
        {selectCurves(fig.curves, field, level, 0), selectCurves(fig.curves, field, level, 1)});
  const bool lociOnly = d.zeroSetFactors && levels.size() == 1 && levels[0] == 0;
  // Each curve's colour: the actuators' own for the three lengths, else the ramp of levels
  // (blue for one).
  const auto colourOf = [&](std::size_t n, double rgb[3]) {
    if (lengthsMeet) {
      std::copy(kSeriesColours[n], kSeriesColours[n] + 3, rgb);
    } else if (levels.size() > 1) {
      levelColour(n, levels.size(), rgb);
    } else {
      std::copy(kBlue, kBlue + 3, rgb);
    }
  };

  // Where the three lengths meet: each point is an orientation with all three lengths, named by
  // its number among `loci fk`'s modes.
  std::vector<Vec2> meet;
  std::vector<int> modeNumbers;
  if (lengthsMeet) {
    const Vec3 lengths(levels[0], levels[1], levels[2]);
    meet = lengthCommonPoints(fig.plane(), scene.manipulator, c, lengths);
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

  // The heading, and a key of the curve families drawn (only those drawn).
  std::string headingText =
      lociOnly ? "Singularity loci, " + std::string(d.label) + " = 0" : levelsText(f, levels);
  if (lengthsMeet) {
    headingText.clear();
    for (const auto& [field, level] : drawn)
      headingText += (headingText.empty() ? "" : ", ") + levelsText(field, {level});
  }
  // When level 0 of a factored field (det D) is drawn, a key of its families, in the colours
  // they are drawn in, listing only those drawn.
  const auto zero = std::find(levels.begin(), levels.end(), 0.0);
  std::vector<std::pair<std::string, std::array<double, 3>>> key;
  if (lengthsMeet) {
    for (std::size_t n = 0; n < 3; ++n) {
      std::array<double, 3> rgb{};
      colourOf(n, rgb.data());
      key.emplace_back("━ " + std::string(describe(drawn[n].field).label), rgb);
    }
    key.emplace_back("● where all three meet: " + std::to_string(meet.size()) +
                         (meet.size() == 1 ? " orientation" : " orientations") +
                         " with these lengths in the plane (loci fk's mode numbers)",
                     std::array<double, 3>{0, 0, 0});
  }
  if (!overlays.path.empty()) {
    char span[96];
    std::snprintf(span, sizeof span, "━ the path, t from %.4g to %.4g", overlays.path.front().t,
                  overlays.path.back().t);
    key.emplace_back(span, std::array<double, 3>{0, 0, 0});
    key.emplace_back(overlays.crossings.empty()
                         ? "it does not cross det D_{ω} = 0"
                         : "● where it crosses det D_{ω} = 0: " + crossingTimes(overlays.crossings),
                     std::array<double, 3>{0, 0, 0});
  }
  if (!overlays.marks.empty())
    key.emplace_back(overlays.marks.size() == 1 ? "○ the marked pose" : "○ the marked poses",
                     std::array<double, 3>{0, 0, 0});
  if (d.zeroSetFactors && zero != levels.end() && !lengthsMeet) {
    const std::size_t n = static_cast<std::size_t>(zero - levels.begin());
    std::array<double, 3> own{kBlue[0], kBlue[1], kBlue[2]};
    if (levels.size() > 1) levelColour(n, levels.size(), own.data());
    if (curves[n].own->GetNumberOfLines() > 0)
      key.emplace_back(
          "━ " + std::string(describe((*d.zeroSetFactors)[0]).label) + " = 0: the manipulator",
          own);
    if (curves[n].angles->GetNumberOfLines() > 0)
      key.emplace_back("━ " + std::string(describe((*d.zeroSetFactors)[1]).label) +
                           " = 0: the parametrisation only",
                       std::array<double, 3>{kGrey[0], kGrey[1], kGrey[2]});
  }

  // Margins in pixels, measured for the labels: heading and key above, tick labels and axis
  // titles below and to the left.
  const double top = gap + headingHeight + 0.5 * gap +
                     static_cast<double>(key.size()) * 1.1 * labelHeight + 2 * gap;
  const std::string uTitle = coordinateAxisLabel(c, p.uAxis());
  const std::string vTitle = coordinateAxisLabel(c, p.vAxis());
  const double bottom = gap + labelHeight + 2 * gap + headingHeight + 2 * gap;
  const double W = canvas.width(), H = canvas.height();
  const auto width = [&](const std::string& s) { return measureText(s, label)[0]; };
  const auto height = [&](const std::string&) { return labelHeight; };
  AxisTicks uTicks, vTicks;
  double left = 0, right = 0, bx0 = 0, by0 = 0, bw = 0, bh = 0;
  double vLabelWidth = width(formatNumber(v1, "%.0f"));
  for (int pass = 0; pass < 2; ++pass) {
    left = 2 * gap + headingHeight + 2 * gap + vLabelWidth + gap;
    right = 0.5 * width(formatNumber(u1, "%.0f")) + 2 * gap;
    const double aw = std::max(W - left - right, 10.0), ah = std::max(H - top - bottom, 10.0);
    if (scene.equalAspect) {
      const double k = std::max((u1 - u0) / aw, (v1 - v0) / ah);
      bw = (u1 - u0) / k;
      bh = (v1 - v0) / k;
    } else {
      bw = aw;
      bh = ah;
    }
    bx0 = left + 0.5 * (aw - bw);
    by0 = bottom + 0.5 * (ah - bh);
    uTicks = chooseTicks(u0, u1, bw, true, width, 2 * gap);
    vTicks = chooseTicks(v0, v1, bh, true, height, labelHeight);
    vLabelWidth = 0;
    for (const std::string& s : vTicks.labels) vLabelWidth = std::max(vLabelWidth, width(s));
  }

  // World: x = u, y = v · sy (sy = 1 at equal aspect), k degrees of u per pixel.
  const double k = (u1 - u0) / bw;
  const double sy = bh * k / (v1 - v0);
  const auto at = [&](double u, double v) { return Vec3(u, v * sy, 0); };

  vtkRenderer* r = canvas.addRenderer(0, 0, W, H);
  for (std::size_t n = 0; n < levels.size(); ++n) {
    double colour[3];
    colourOf(n, colour);
    for (const auto& [data, rgb] : {std::pair{curves[n].own, static_cast<const double*>(colour)},
                                    {curves[n].angles, kGrey}}) {
      auto actor = curveActor(thinnedForDrawing(data, 1.5 * k, sy), rgb, style.line());
      actor->SetScale(1, sy, 1);
      canvas.noteCurves(actor, data);
      r->AddActor(actor);
    }
  }

  // The frame, inward ticks, tick labels and axis titles.
  const double tick = style.tick() * k;
  Lines frame;
  frame.add(at(u0, v0), at(u1, v0));
  frame.add(at(u1, v0), at(u1, v1));
  frame.add(at(u1, v1), at(u0, v1));
  frame.add(at(u0, v1), at(u0, v0));
  for (std::size_t n = 0; n < uTicks.values.size(); ++n) {
    const double u = uTicks.values[n];
    frame.add(at(u, v0), at(u, v0) + Vec3(0, tick, 0));
    frame.add(at(u, v1), at(u, v1) - Vec3(0, tick, 0));
    addText(r, uTicks.labels[n], label, Anchor::inWorld(at(u, v0)), VTK_TEXT_CENTERED, VTK_TEXT_TOP,
            0, -gap);
  }
  for (std::size_t n = 0; n < vTicks.values.size(); ++n) {
    const double v = vTicks.values[n];
    frame.add(at(u0, v), at(u0, v) + Vec3(tick, 0, 0));
    frame.add(at(u1, v), at(u1, v) - Vec3(tick, 0, 0));
    addText(r, vTicks.labels[n], label, Anchor::inWorld(at(u0, v)), VTK_TEXT_RIGHT,
            VTK_TEXT_CENTERED, -gap, 0);
  }
  const vtkSmartPointer<vtkActor> frameActor = frame.actor(kBlack, style.frame());
  canvas.noteFrame(frameActor);
  r->AddActor(frameActor);
  addText(r, uTitle, heading, Anchor::inWorld(at(0.5 * (u0 + u1), v0)), VTK_TEXT_CENTERED,
          VTK_TEXT_TOP, 0, -(3 * gap + labelHeight));
  addText(r, vTitle, heading, Anchor::inWorld(at(u0, 0.5 * (v0 + v1))), VTK_TEXT_CENTERED,
          VTK_TEXT_BOTTOM, -(3 * gap + vLabelWidth), 0, 90);

  // The meeting points: black discs with a white rim, numbered beside them.
  if (!meet.empty()) {
    std::vector<Vec3> centres;
    for (const Vec2& uv : meet) centres.push_back(at(uv[0], uv[1]));
    const double radius = 0.6 * labelHeight;
    r->AddActor(discsActor(centres, 1.4 * radius * k, 1.4 * radius * k, kWhite, 0.1));
    r->AddActor(discsActor(centres, radius * k, radius * k, kBlack, 0.2));
    for (std::size_t n = 0; n < meet.size(); ++n)
      if (modeNumbers[n] > 0)
        addText(r, std::to_string(modeNumbers[n]),
                TextStyle{style.labelFont(), false, kBlack, true}, Anchor::inWorld(centres[n]),
                VTK_TEXT_LEFT, VTK_TEXT_BOTTOM, 1.2 * radius, 1.2 * radius);
  }

  // The path, its crossings (filled discs) and the marks (rings), over the curves.
  {
    const double radius = 0.45 * labelHeight;
    if (!overlays.path.empty()) {
      Lines line;
      for (std::size_t n = 0; n + 1 < overlays.path.size(); ++n) {
        const Vec3& a = overlays.path[n].values;
        const Vec3& b = overlays.path[n + 1].values;
        line.add(at(a[p.uAxis()], a[p.vAxis()]) + Vec3(0, 0, 0.3),
                 at(b[p.uAxis()], b[p.vAxis()]) + Vec3(0, 0, 0.3));
      }
      r->AddActor(line.actor(kBlack, 1.3 * style.line()));
      std::vector<Vec3> centres;
      for (const PathCrossing& x : overlays.crossings)
        centres.push_back(at(x.anglesDeg[p.uAxis()], x.anglesDeg[p.vAxis()]));
      r->AddActor(discsActor(centres, 1.4 * radius * k, 1.4 * radius * k, kWhite, 0.4));
      r->AddActor(discsActor(centres, radius * k, radius * k, kBlack, 0.5));
    }
    std::vector<Vec3> marks;
    for (const Vec3& q : overlays.marks) marks.push_back(at(q[p.uAxis()], q[p.vAxis()]));
    r->AddActor(discsActor(marks, 1.3 * radius * k, 1.3 * radius * k, kBlack, 0.6));
    r->AddActor(discsActor(marks, 0.7 * radius * k, 0.7 * radius * k, kWhite, 0.7));
  }

  // Heading and key, centred over the frame and standing on it (the frame may sit lower than
  // the panel's top when equal aspect leaves room).
  const Vec3 frameTop = at(0.5 * (u0 + u1), v1);
  const double keyHeight = static_cast<double>(key.size()) * 1.1 * labelHeight;
  addText(r, headingText, heading, Anchor::inWorld(frameTop), VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM, 0,
          2 * gap + keyHeight + 0.5 * gap);
  for (std::size_t n = 0; n < key.size(); ++n) {
    const TextStyle entry{style.labelFont(), false, key[n].second.data()};
    addText(r, key[n].first, entry, Anchor::inWorld(frameTop), VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM,
            0, 2 * gap + 1.1 * labelHeight * static_cast<double>(key.size() - 1 - n));
  }

  // Several levels: each labelled on one of its curves, in its colour, where the label is
  // inside the frame and clear of the labels already placed (pixel distances).
  if (levels.size() > 1 && !lengthsMeet) {
    const ValuesText values = valuesText(f, levels);
    std::vector<std::pair<Vec2, std::array<double, 2>>> placed;  // centre (px), extent
    for (std::size_t n = 0; n < levels.size(); ++n) {
      const std::array<double, 2> extent = measureText(values.values[n], label);
      for (const Vec2& uv : labelCandidates(curves[n].own)) {
        const Vec2 px(bx0 + (uv[0] - u0) / k, by0 + (uv[1] - v0) * sy / k);
        const bool inside =
            px[0] - 0.5 * extent[0] > bx0 + gap && px[0] + 0.5 * extent[0] < bx0 + bw - gap &&
            px[1] - 0.5 * extent[1] > by0 + gap && px[1] + 0.5 * extent[1] < by0 + bh - gap;
        const bool clear = std::all_of(placed.begin(), placed.end(), [&](const auto& other) {
          return std::abs(px[0] - other.first[0]) > 0.5 * (extent[0] + other.second[0]) + gap ||
                 std::abs(px[1] - other.first[1]) > 0.5 * (extent[1] + other.second[1]) + gap;
        });
        if (!inside || !clear) continue;
        placed.push_back({px, extent});
        double colour[3];
        levelColour(n, levels.size(), colour);
        const TextStyle inLine{style.labelFont(), false, colour, true};
        addText(r, values.values[n], inLine, Anchor::inWorld(at(uv[0], uv[1])), VTK_TEXT_CENTERED,
                VTK_TEXT_CENTERED);
        break;
      }
    }
  }

  // What the picture alone cannot say, in the middle of the frame.
  std::string said;
  for (const std::string& s : contourStatements(panel, scene, fig))
    said += (said.empty() ? "" : "\n") + wrapText(s, label, bw - 4 * gap);
  if (!said.empty())
    addText(r, said, TextStyle{style.labelFont(), false, kBlack, true},
            Anchor::inWorld(at(0.5 * (u0 + u1), 0.5 * (v0 + v1))), VTK_TEXT_CENTERED,
            VTK_TEXT_CENTERED);

  // Parallel projection: the frame at its pixel box.
  vtkCamera* camera = r->GetActiveCamera();
  camera->ParallelProjectionOn();
  const double fx = u0 + (0.5 * W - bx0) * k, fy = v0 * sy + (0.5 * H - by0) * k;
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

  double estimateBytes(const Panel&, double, double) const override { return 0; }

  std::string titlePhrase(const Panel& panel) const override {
    const Field f = panel.fields[0];
    const std::vector<double> levels = panel.numbers("levels", kDefaultLevels);
    if (threeLengths(panel)) {
      std::string phrase;
      for (const auto& [field, level] : drawnCurves(panel))
        phrase += (phrase.empty() ? "" : ", ") + levelsText(field, {level});
      return "level curves " + phrase + " and where they meet";
    }
    if (describe(f).zeroSetFactors && levels.size() == 1 && levels[0] == 0)
      return "the singularity loci " + std::string(describe(f).label) + " = 0";
    return "level curves " + levelsText(f, levels);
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
