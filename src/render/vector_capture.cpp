/// @file vector_capture.cpp
/// @brief Reading a rendered figure's VTK scene as a vector page (vector_page.hpp).
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkActor2DCollection.h>
#include <vtkActorCollection.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "render/offscreen_window.hpp"
#include "render/panel_canvas.hpp"
#include "render/png_image.hpp"
#include "render/text.hpp"
#include "render/vector_page.hpp"

namespace loci {

double pagePixelsPerInch(double figureScale) {
  return 150 * figureScale;
}

int rasterScaleFor(double figureScale) {
  return std::max(1, static_cast<int>(std::ceil(300 / pagePixelsPerInch(figureScale) - 1e-9)));
}

namespace {

/// A renderer's viewport in the page's pixels: x0, y0 (top), x1, y1 (bottom), on whole pixels
/// as OpenGL's viewport has them.
std::array<double, 4> viewportRect(vtkRenderer* r, double width, double height) {
  const double* v = r->GetViewport();
  return {std::round(v[0] * width), height - std::round(v[3] * height), std::round(v[2] * width),
          height - std::round(v[1] * height)};
}

bool isScene(const DrawingNotes& notes, const vtkRenderer* r) {
  return std::find(notes.scenes.begin(), notes.scenes.end(), r) != notes.scenes.end();
}

class Capture {
 public:
  Capture(vtkRenderer* renderer, double height) : renderer_(renderer), height_(height) {}

  /// A display point (pixels from the window's bottom left) on the page.
  Vec2 page(const double* display) const { return {display[0], height_ - display[1]}; }

  /// A world point through the actor's matrix and the camera, on the page.
  Vec2 ofWorld(vtkMatrix4x4* matrix, const double x[3]) const {
    const double in[4] = {x[0], x[1], x[2], 1};
    double out[4];
    matrix->MultiplyPoint(in, out);
    world_->SetCoordinateSystemToWorld();
    world_->SetValue(out[0] / out[3], out[1] / out[3], out[2] / out[3]);
    return page(world_->GetComputedDoubleDisplayValue(renderer_));
  }

  /// The lines and polygons of `data`, each cell a path, through `toPage`.
  template <typename ToPage>
  void cells(vtkPolyData* data, const Rgb& colour, double width, const std::string& role,
             const ToPage& toPage, VectorGroup& group) const {
    vtkNew<vtkIdList> ids;
    for (auto [cells, filled] : {std::pair{data->GetLines(), false}, {data->GetPolys(), true}}) {
      if (cells == nullptr) continue;
      for (cells->InitTraversal(); cells->GetNextCell(ids);) {
        VectorPath path{{}, filled, filled, colour, width, role};
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
          double x[3];
          data->GetPoint(ids->GetId(k), x);
          path.points.push_back(toPage(x));
        }
        if (path.points.size() >= 2) group.items.emplace_back(std::move(path));
      }
    }
  }

  void actor3D(vtkActor* actor, const DrawingNotes& notes, VectorGroup& group) const {
    if (actor->GetMapper() == nullptr) return;
    auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
    if (auto it = notes.wholeCurves.find(actor); it != notes.wholeCurves.end()) data = it->second;
    if (data == nullptr) return;
    const auto role = notes.roles.find(actor);
    vtkProperty* p = actor->GetProperty();
    const Rgb colour{p->GetColor()[0], p->GetColor()[1], p->GetColor()[2]};
    vtkMatrix4x4* matrix = actor->GetMatrix();
    cells(
        data, colour, p->GetLineWidth(), role == notes.roles.end() ? "" : role->second,
        [&](const double* x) { return ofWorld(matrix, x); }, group);
  }

  void actor2D(vtkActor2D* actor, VectorGroup& group) const {
    if (auto* text = vtkTextActor::SafeDownCast(actor)) return textActor(text, group);
    auto* mapper = vtkPolyDataMapper2D::SafeDownCast(actor->GetMapper());
    if (mapper == nullptr) return;
    auto* data = vtkPolyData::SafeDownCast(mapper->GetInput());
    if (data == nullptr || data->GetNumberOfPoints() == 0) return;
    vtkCoordinate* system = mapper->GetTransformCoordinate();
    vtkNew<vtkCoordinate> c;
    c->SetCoordinateSystem(system ? system->GetCoordinateSystem() : VTK_VIEWPORT);
    const auto toPage = [&](const double* x) {
      c->SetValue(x[0], x[1], 0);
      return page(c->GetComputedDoubleDisplayValue(renderer_));
    };
    vtkDataArray* colours = data->GetPointData()->GetScalars();
    if (colours != nullptr && colours->GetNumberOfComponents() >= 3 &&
        data->GetNumberOfPolys() > 0) {
      // Polygons shaded by point colours: a colour bar, one gradient over its bounds, along
      // whichever of its sides the colours change (its points across the strip share one).
      std::map<double, Rgb> byHeight, byWidth;  // page y, page x → colour
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (vtkIdType k = 0; k < data->GetNumberOfPoints(); ++k) {
        const Vec2 at = toPage(data->GetPoint(k));
        x0 = std::min(x0, at[0]), x1 = std::max(x1, at[0]);
        y0 = std::min(y0, at[1]), y1 = std::max(y1, at[1]);
        const double scale = colours->GetDataType() == VTK_UNSIGNED_CHAR ? 255.0 : 1.0;
        const Rgb colour{colours->GetComponent(k, 0) / scale, colours->GetComponent(k, 1) / scale,
                         colours->GetComponent(k, 2) / scale};
        byHeight[at[1]] = colour;
        byWidth[at[0]] = colour;
      }
      VectorGradient g;
      g.rect = {x0, y0, x1, y1};
      g.horizontal = byWidth.size() > byHeight.size();
      if (g.horizontal) {
        for (const auto& [x, colour] : byWidth) {
          g.t.push_back(x1 > x0 ? (x - x0) / (x1 - x0) : 0);
          g.stops.push_back(colour);
        }
      } else {
        for (auto it = byHeight.rbegin(); it != byHeight.rend(); ++it) {
          g.t.push_back(y1 > y0 ? (y1 - it->first) / (y1 - y0) : 0);
          g.stops.push_back(it->second);
        }
      }
      group.items.emplace_back(std::move(g));
      return;
    }
    vtkProperty2D* p = actor->GetProperty();
    cells(data, {p->GetColor()[0], p->GetColor()[1], p->GetColor()[2]}, p->GetLineWidth(), "",
          toPage, group);
  }

  /// A run placed as text.cpp places it: left and bottom justified at its position, the
  /// bottom its font line's, turned about the position.
  void textActor(vtkTextActor* actor, VectorGroup& group) const {
    const char* input = actor->GetInput();
    if (input == nullptr || *input == '\0') return;
    vtkTextProperty* p = actor->GetTextProperty();
    VectorText t;
    t.text = input;
    t.size = p->GetFontSize();
    // VTK draws a font file's own face, whatever the bold flag says (styleText gives it
    // DejaVuSans.ttf): so do the vectors, as the PNG shows.
    t.bold = p->GetFontFamily() == VTK_FONT_FILE ? false : p->GetBold() != 0;
    t.colour = {p->GetColor()[0], p->GetColor()[1], p->GetColor()[2]};
    t.degrees = p->GetOrientation();
    t.background = p->GetBackgroundOpacity() > 0;
    // White glyphs on a white box are a box alone (text.cpp draws a label's boxes so).
    t.ink = !(t.background && t.colour == Rgb{1, 1, 1});
    const RunExtent extent = runExtent(t.text, p->GetFontSize(), t.bold);
    t.width = extent.width;
    t.ascent = extent.ascent;
    t.descent = extent.descent;
    const Vec2 corner =
        page(actor->GetPositionCoordinate()->GetComputedDoubleDisplayValue(renderer_));
    // Up the page from the corner by the descent, along the turned run.
    const double a = t.degrees * M_PI / 180;
    t.origin = corner + t.descent * Vec2(-std::sin(a), -std::cos(a));
    group.items.emplace_back(std::move(t));
  }

 private:
  vtkRenderer* renderer_;
  double height_;
  vtkNew<vtkCoordinate> world_;
};

}  // namespace

VectorPage captureVectorPage(vtkRenderWindow* window, const DrawingNotes& notes) {
  VectorPage page;
  page.width = window->GetSize()[0];
  page.height = window->GetSize()[1];
  for (int layer = 0; layer < std::max(1, window->GetNumberOfLayers()); ++layer) {
    vtkRendererCollection* renderers = window->GetRenderers();
    renderers->InitTraversal();
    while (vtkRenderer* r = renderers->GetNextItem()) {
      if (r->GetLayer() != layer) continue;
      VectorGroup group;
      group.clip = viewportRect(r, page.width, page.height);
      group.background = layer == 0;
      if (isScene(notes, r)) {
        if (layer == 0) group.items.emplace_back(VectorPicture{group.clip, {}});
        if (!group.items.empty()) page.groups.push_back(std::move(group));
        continue;
      }
      const Capture capture(r, page.height);
      // Opaque geometry as the depth test orders it (lifted in z over the curves), then the
      // 2D props in the order added, as VTK draws its overlay pass.
      std::vector<vtkActor*> actors;
      vtkActorCollection* all = r->GetActors();
      all->InitTraversal();
      while (vtkActor* a = all->GetNextActor())
        if (a->GetVisibility()) actors.push_back(a);
      std::stable_sort(actors.begin(), actors.end(), [](vtkActor* a, vtkActor* b) {
        return a->GetBounds()[5] < b->GetBounds()[5];  // its highest z, lifts included
      });
      for (vtkActor* a : actors) capture.actor3D(a, notes, group);
      vtkActor2DCollection* all2D = r->GetActors2D();
      all2D->InitTraversal();
      while (vtkActor2D* a = all2D->GetNextActor2D())
        if (a->GetVisibility()) capture.actor2D(a, group);
      page.groups.push_back(std::move(group));
    }
  }
  return page;
}

RgbImage drawScenesLarger(OffscreenWindow& window, const DrawingNotes& notes, int factor) {
  vtkRenderWindow* w = window.window();
  const double width = w->GetSize()[0], height = w->GetSize()[1];
  vtkRendererCollection* renderers = w->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* r = renderers->GetNextItem()) {
    if (!isScene(notes, r)) {
      r->DrawOff();  // its props are vectors
      continue;
    }
    // On the PNG's whole pixels, so that the larger drawing's are exactly `factor` times them.
    const auto [x0, y0, x1, y1] = viewportRect(r, width, height);
    r->SetViewport(x0 / width, 1 - y1 / height, x1 / width, 1 - y0 / height);
    vtkActorCollection* actors = r->GetActors();
    actors->InitTraversal();
    while (vtkActor* a = actors->GetNextActor()) {
      a->GetProperty()->SetLineWidth(factor * a->GetProperty()->GetLineWidth());
      a->GetProperty()->SetPointSize(factor * a->GetProperty()->GetPointSize());
    }
    vtkActor2DCollection* actors2D = r->GetActors2D();
    actors2D->InitTraversal();
    while (vtkActor2D* a = actors2D->GetNextActor2D()) {
      if (auto* text = vtkTextActor::SafeDownCast(a)) {
        // Its size, and its offset in pixels from its anchor.
        vtkTextProperty* p = text->GetTextProperty();
        p->SetFontSize(factor * p->GetFontSize());
        double* at = text->GetPositionCoordinate()->GetValue();
        text->GetPositionCoordinate()->SetValue(factor * at[0], factor * at[1]);
        continue;
      }
      a->GetProperty()->SetLineWidth(factor * a->GetProperty()->GetLineWidth());
      auto* mapper = vtkPolyDataMapper2D::SafeDownCast(a->GetMapper());
      vtkCoordinate* system = mapper ? mapper->GetTransformCoordinate() : nullptr;
      auto* data = mapper ? vtkPolyData::SafeDownCast(mapper->GetInput()) : nullptr;
      if (data && data->GetPoints() && system &&
          system->GetCoordinateSystem() == VTK_VIEWPORT) {  // pixels of the viewport
        vtkPoints* points = data->GetPoints();
        for (vtkIdType k = 0; k < points->GetNumberOfPoints(); ++k) {
          double x[3];
          points->GetPoint(k, x);
          points->SetPoint(k, factor * x[0], factor * x[1], x[2]);
        }
        points->Modified();
      }
    }
  }
  window.resize(static_cast<int>(width) * factor, static_cast<int>(height) * factor);
  return toRgbImage(window.render());
}

void fillPictures(VectorPage& page, const RgbImage& image, int factor) {
  for (VectorGroup& group : page.groups)
    for (auto& item : group.items) {
      auto* picture = std::get_if<VectorPicture>(&item);
      if (picture == nullptr) continue;
      const int x0 = static_cast<int>(picture->rect[0]) * factor;
      const int y0 = static_cast<int>(picture->rect[1]) * factor;
      const int x1 = std::min(static_cast<int>(picture->rect[2]) * factor, image.width);
      const int y1 = std::min(static_cast<int>(picture->rect[3]) * factor, image.height);
      RgbImage& crop = picture->pixels;
      crop.width = std::max(0, x1 - x0);
      crop.height = std::max(0, y1 - y0);
      crop.rgb.resize(static_cast<std::size_t>(crop.width) * crop.height * 3);
      for (int y = 0; y < crop.height; ++y)
        std::copy_n(image.pixel(x0, y0 + y), 3 * static_cast<std::size_t>(crop.width),
                    crop.rgb.data() + 3 * static_cast<std::size_t>(y) * crop.width);
    }
}

}  // namespace loci
