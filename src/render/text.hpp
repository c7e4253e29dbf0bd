/// @file text.hpp
/// @brief Labels in DejaVu Sans with real sub- and superscripts (figure/markup.hpp), anchored at
/// a world point or a point of the viewport, sized in pixels.
#pragma once

#include <array>
#include <string>

#include "kinematics/types.hpp"
#include "render/drawing.hpp"

class vtkRenderer;

namespace loci {

struct TextStyle {
  double size = 15;  ///< pixels
  bool bold = false;
  const double* colour = kBlack;
  bool background = false;  ///< on an opaque white box (labels drawn over curves)
};

/// Where a label is anchored: a world point, or (x, y) in normalised viewport coordinates.
struct Anchor {
  bool world = true;
  Vec3 at = Vec3::Zero();
  static Anchor inWorld(const Vec3& p) { return {true, p}; }
  static Anchor inViewport(double x, double y) { return {false, Vec3(x, y, 0)}; }
};

/// The extent of one run of text (one size and weight) as VTK draws it, in pixels: its width,
/// and its font line's ascent and descent at that size.
struct RunExtent {
  double width = 0;
  double ascent = 0, descent = 0;
};
RunExtent runExtent(const std::string& text, int size, bool bold);

/// The extent of a label in pixels: its width, and its line's height (ascent + descent of the
/// font at the style's size, the same for every text of that size).
std::array<double, 2> measureText(const std::string& markup, const TextStyle& style);

/// `markup` broken into lines at spaces (outside sub- and superscripts) so that each line is at
/// most `maxWidth` pixels wide, where the words allow.
std::string wrapText(const std::string& markup, const TextStyle& style, double maxWidth);

/// Draws a label (several lines if `markup` holds line breaks) so that its box stands on the
/// anchor as `horizontal` (VTK_TEXT_LEFT, _CENTERED, _RIGHT) and `vertical` (VTK_TEXT_BOTTOM,
/// _CENTERED, _TOP) say, moved by (dx, dy) pixels, and turned by `degrees` about the anchor.
///
/// A label on a box (style.background) draws its runs' boxes in `renderer` and its glyphs in
/// `glyphLayer`, a renderer over it (PanelCanvas::addOverlay): VTK draws a 2D actor's opaque
/// pixels into the depth buffer, so a box drawn in the same renderer hides whatever of a later
/// run's ink falls on it (a subscript's top under its neighbour's box).
void addText(vtkRenderer* renderer, const std::string& markup, const TextStyle& style,
             const Anchor& anchor, int horizontal, int vertical, double dx = 0, double dy = 0,
             double degrees = 0, vtkRenderer* glyphLayer = nullptr);

}  // namespace loci
