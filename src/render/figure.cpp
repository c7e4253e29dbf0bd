/// @file figure.cpp
/// @brief The figure pipeline: sample the domain, contour and refine every curve the panels ask
/// for, then stack the panels under a title band and let each kind draw its own.
#include "render/figure.hpp"

#include <vtkAppendPolyData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>

#include "figure/layout.hpp"
#include "figure/markup.hpp"
#include "figure/panel_kind.hpp"
#include "figure/titles.hpp"
#include "render/offscreen_window.hpp"
#include "render/panel_canvas.hpp"
#include "render/text.hpp"

namespace loci {

double estimateFigureBytes(const Scene& scene) {
  constexpr double kFixed = 300e6;  // VTK, Mesa's llvmpipe and their caches, measured
  constexpr double kPerValue = 16;  // a sampled value, and its vtkImageData copy
  constexpr double kPerPixel = 50;  // 4× multisampled colour and depth, resolve, read-back
  const double samples =
      static_cast<double>(std::visit([](const auto& d) { return d.size(); }, scene.domain));
  const double pixels = static_cast<double>(scene.size[0]) * scene.size[1];
  double bytes =
      kFixed + samples * kPerValue * static_cast<double>(kAllFields.size()) + pixels * kPerPixel;
  for (const Panel& panel : scene.panels) bytes += panel.kind->estimateBytes(panel, samples);
  return bytes;
}

Figure computeFigure(const Scene& scene) {
  Figure fig;
  if (const Plane* plane = std::get_if<Plane>(&scene.domain)) {
    fig.sampled = samplePlane(scene.manipulator, *scene.parametrisation, *plane);
    fig.fields = toImageData(fig.plane());
  } else {
    std::vector<Field> fields;
    for (const Panel& panel : scene.panels)
      for (Field f : panel.fields)
        if (std::find(fields.begin(), fields.end(), f) == fields.end()) fields.push_back(f);
    fig.sampled = sampleVolume(scene.manipulator, *scene.parametrisation,
                               std::get<Volume>(scene.domain), fields);
    fig.fields = toImageData(fig.volume());
    fig.curves = vtkSmartPointer<vtkPolyData>::New();  // level curves are drawn over planes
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
  if (std::holds_alternative<SampledPlane>(fig.sampled)) {
    vtkNew<vtkAppendPolyData> append;
    for (const auto& [field, levels] : wanted)
      append->AddInputData(levelCurves(fig.plane(), fig.fields, scene.manipulator,
                                       *scene.parametrisation, field, levels));
    if (wanted.empty()) {
      fig.curves = levelCurves(fig.plane(), fig.fields, scene.manipulator, *scene.parametrisation,
                               Field::DetD, {});
    } else {
      append->Update();
      fig.curves = append->GetOutput();
    }
  }

  // What the panels must say in words, for stderr as well.
  for (std::size_t k = 0; k < scene.panels.size(); ++k)
    for (const std::string& s : scene.panels[k].kind->statements(scene.panels[k], scene, fig))
      fig.notes.push_back("panels[" + std::to_string(k) + "]: " + plainText(s));
  return fig;
}

void renderFigure(const Scene& scene, Figure& fig, OffscreenWindow& window) {
  const double width = scene.size[0], height = scene.size[1];
  const FigureStyle style{figureScale(scene)};
  window.clear();
  window.resize(scene.size[0], scene.size[1]);
  vtkRenderWindow* w = window.window();

  // The title band on top, as high as its lines, then the panels stacked by their shares.
  const TextStyle titleStyle{style.titleFont(), true};
  const std::string title = wrapText(scene.title.empty() ? defaultTitle(scene) : scene.title,
                                     titleStyle, width - 8 * style.gap());
  const double band = measureText(title, titleStyle)[1] + 5 * style.gap();
  vtkNew<vtkRenderer> titleRenderer;
  titleRenderer->SetViewport(0, 1 - band / height, 1, 1);
  titleRenderer->SetBackground(1, 1, 1);
  addText(titleRenderer, title, titleStyle, Anchor::inViewport(0.5, 0.5), VTK_TEXT_CENTERED,
          VTK_TEXT_CENTERED);
  w->AddRenderer(titleRenderer);

  double total = 0;
  for (const Panel& panel : scene.panels) total += panel.height;
  double top = 1 - band / height;
  for (const Panel& panel : scene.panels) {
    const double share = (1 - band / height) * panel.height / total;
    PanelCanvas canvas(w, {0, top - share, 1, top}, width, height, style);
    panel.kind->draw(canvas, panel, scene, fig);
    top -= share;
  }
  fig.image = window.render();
}

}  // namespace loci
