/// @file panel_canvas.cpp
#include "render/panel_canvas.hpp"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace loci {

vtkRenderer* PanelCanvas::addRenderer(double x0, double y0, double x1, double y1) {
  vtkNew<vtkRenderer> r;
  const double w = viewport_[2] - viewport_[0], h = viewport_[3] - viewport_[1];
  r->SetViewport(viewport_[0] + w * x0 / width(), viewport_[1] + h * y0 / height(),
                 viewport_[0] + w * x1 / width(), viewport_[1] + h * y1 / height());
  r->SetBackground(1, 1, 1);
  window_->AddRenderer(r);
  return r;  // the window holds it
}

vtkRenderer* PanelCanvas::addSceneRenderer(double x0, double y0, double x1, double y1) {
  vtkRenderer* r = addRenderer(x0, y0, x1, y1);
  notes_.scenes.push_back(r);
  return r;
}

void PanelCanvas::noteCurves(const vtkProp* actor, vtkPolyData* whole) {
  notes_.wholeCurves[actor] = whole;
  notes_.roles[actor] = "curve";
}

vtkRenderer* PanelCanvas::addOverlay(vtkRenderer* under) {
  vtkNew<vtkRenderer> r;
  r->SetViewport(under->GetViewport());
  r->SetLayer(1);
  r->SetActiveCamera(under->GetActiveCamera());
  if (window_->GetNumberOfLayers() < 2) window_->SetNumberOfLayers(2);
  window_->AddRenderer(r);
  if (std::find(notes_.scenes.begin(), notes_.scenes.end(), under) != notes_.scenes.end())
    notes_.scenes.push_back(r);
  return r;
}

}  // namespace loci
