/// @file contour_panel.cpp
/// @brief The `contour` panel kind: the level curves of one field in the plane, refined onto
/// the exact curves, with 2D axes at equal aspect. det D = 0 is drawn as its factors' zero sets:
/// the manipulator's (det D_ω = 0, blue) and the parametrisation's (det E = 0, grey).
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>

#include "figure/panel_kind.hpp"
#include "figure/ticks.hpp"
#include "figure/titles.hpp"
#include "render/drawing.hpp"
#include "render/figure.hpp"

namespace loci {
namespace {

constexpr std::array kContourKeys{
    SceneKey{"panels", "levels", KeyType::NumberList, "[0]",
             "Contour panels: the levels drawn, in the field's unit (mm⁶ or mm); 1 to 16."},
};

void drawLevelCurves(vtkRenderer* r, const Panel& panel, const Scene& scene, const Figure& fig,
                     double viewportAspect) {
  const Plane& p = fig.plane().plane;
  const Parametrisation& c = *scene.parametrisation;
  const std::vector<double> levels = panel.numbers("levels", {0.0});
  const double u0 = p.uRange[0], u1 = p.uRange[1], v0 = p.vRange[0], v1 = p.vRange[1];
  const double span = std::max(u1 - u0, v1 - v0);
  const double tick = 0.015 * span;

  const Field f = panel.fields[0];
  bool representationLines = false;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const double* colour = levels.size() == 1 ? kBlue : kSeriesColours[k % 3];
    r->AddActor(curveActor(selectCurves(fig.curves, f, levels[k], 0), colour, 2.0));
    vtkSmartPointer<vtkPolyData> angles = selectCurves(fig.curves, f, levels[k], 1);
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
  r->AddActor2D(worldText(coordinateAxisLabel(c, p.uAxis()), titleSize, 0.5 * (u0 + u1),
                          v0 - 0.1 * span, VTK_TEXT_CENTERED, VTK_TEXT_TOP));
  auto vTitle = worldText(coordinateAxisLabel(c, p.vAxis()), titleSize, u0 - 0.12 * span,
                          0.5 * (v0 + v1), VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM);
  vTitle->GetTextProperty()->SetOrientation(90);
  r->AddActor2D(vTitle);

  std::string heading;
  if (!describe(f).signedAboutZero) {
    for (double level : levels)
      heading += (heading.empty() ? "" : ", ") + std::string(describe(f).label) + " = " +
                 formatNumber(level, "%.4f") + " mm";
  } else {
    heading =
        "Singularity loci, " + std::string(describe(f).label) + " = " + formatNumber(levels[0]);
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

class ContourPanel final : public PanelKind {
 public:
  std::string_view name() const override { return "contour"; }
  std::string_view meaning() const override {
    return "The level curves of one field in the plane, at the panel's `levels`, every vertex "
           "refined onto the exact curve.";
  }
  DomainKind domain() const override { return DomainKind::Plane; }
  std::span<const SceneKey> keys() const override { return kContourKeys; }

  void check(const Panel& panel, const PanelProblem& problem) const override {
    if (panel.fields.size() != 1) problem("fields", "a contour panel draws exactly one field");
    const std::vector<double> levels = panel.numbers("levels", {0.0});
    if (levels.empty())
      problem("levels", "at least one level");
    else if (levels.size() > 16)
      problem("levels", "at most 16 levels");
  }

  std::vector<CurveRequest> curves(const Panel& panel) const override {
    std::vector<CurveRequest> wanted;
    for (double level : panel.numbers("levels", {0.0})) wanted.push_back({panel.fields[0], level});
    return wanted;
  }

  double estimateBytes(const Panel&, double) const override { return 0; }

  std::string titlePhrase(const Panel& panel) const override {
    return "level curves of " + std::string(describe(panel.fields[0]).label);
  }

  void draw(vtkRenderer* renderer, const Panel& panel, const Scene& scene, const Figure& figure,
            const PanelFrame& frame) const override {
    drawLevelCurves(renderer, panel, scene, figure, frame.aspect());
  }
};

}  // namespace

const PanelKind& contourPanelKind() {
  static const ContourPanel kind;
  return kind;
}

}  // namespace loci
