/// @file panel_canvas.hpp
/// @brief A panel's part of the figure: its size in pixels, the figure's scale, and renderers
/// over parts of it.
#pragma once

#include <vtkSmartPointer.h>

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "figure/ticks.hpp"

class vtkPolyData;
class vtkProp;
class vtkRenderWindow;
class vtkRenderer;

namespace loci {

/// What the vector writers need to know of a drawn figure beyond what VTK's props hold
/// (render/vector_page.hpp): which renderers draw 3D scenes, embedded as pictures, and which
/// actors draw thinned curves (drawn whole in vectors) or a plot's frame.
struct DrawingNotes {
  std::vector<const vtkRenderer*> scenes;  ///< in the order added; their overlays too
  std::map<const vtkProp*, vtkSmartPointer<vtkPolyData>> wholeCurves;
  std::map<const vtkProp*, std::string> roles;  ///< "curve", "frame"
  SharedTicks ticks;              ///< the steps of axes over the same range, shared across panels
  std::vector<std::string> said;  ///< what the panels' layouts say, for stderr: "panels[1]: …"
};

/// Sizes of text, lines and margins for a figure of scale `scale` (1 for a figure 1000 pixels
/// wide with room for its panels): a figure at 3× the pixels, scaled down, looks the same.
struct FigureStyle {
  double scale = 1;
  double titleFont() const { return 20 * scale; }
  double headingFont() const { return 17 * scale; }
  double labelFont() const { return 15 * scale; }
  double line() const { return 2 * scale; }     ///< curves
  double frame() const { return 1.5 * scale; }  ///< axes and boxes
  double grid() const { return 0.8 * scale; }
  double gap() const { return 6 * scale; }
  double tick() const { return 7 * scale; }
};

class PanelCanvas {
 public:
  /// The panel occupies `viewport` (normalised: x0, y0, x1, y1) of `window`, which is
  /// `windowWidth` × `windowHeight` pixels.
  PanelCanvas(vtkRenderWindow* window, std::array<double, 4> viewport, double windowWidth,
              double windowHeight, FigureStyle style, DrawingNotes& notes)
      : window_(window),
        viewport_(viewport),
        windowWidth_(windowWidth),
        windowHeight_(windowHeight),
        style_(style),
        notes_(notes) {}

  double width() const { return (viewport_[2] - viewport_[0]) * windowWidth_; }
  double height() const { return (viewport_[3] - viewport_[1]) * windowHeight_; }
  const FigureStyle& style() const { return style_; }
  /// The figure's tick choice for an axis, shared with its other axes over the same range.
  SharedTicks& ticks() { return notes_.ticks; }
  /// Says `sentence` on stderr, about this panel (drawPanels names it).
  void say(const std::string& sentence) { notes_.said.push_back(sentence); }

  /// A white renderer over [x0, x1] × [y0, y1] of the panel, in pixels from its bottom left,
  /// for flat drawing (a plot, a key): in PDF and SVG, each of its props is drawn as vectors.
  vtkRenderer* addRenderer(double x0, double y0, double x1, double y1);
  /// The same for a 3D scene: in PDF and SVG it is embedded as a picture of 300 dpi or more.
  vtkRenderer* addSceneRenderer(double x0, double y0, double x1, double y1);
  /// A renderer over `under` (the window's second layer), with its viewport and camera, that
  /// clears the depth `under` leaves: what it draws is never hidden by what `under` draws.
  vtkRenderer* addOverlay(vtkRenderer* under);

  /// Notes that `actor` draws a thinned copy of `whole` (thinnedForDrawing): vectors draw every
  /// vertex of `whole`.
  void noteCurves(const vtkProp* actor, vtkPolyData* whole);
  /// Notes that `actor` draws a plot's frame (the box of its axes, with its ticks).
  void noteFrame(const vtkProp* actor) { notes_.roles[actor] = "frame"; }

 private:
  vtkRenderWindow* window_;
  std::array<double, 4> viewport_;
  double windowWidth_, windowHeight_;
  FigureStyle style_;
  DrawingNotes& notes_;
};

}  // namespace loci
