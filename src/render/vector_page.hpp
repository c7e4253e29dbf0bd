/// @file vector_page.hpp
/// @brief A drawn figure as a page of vector items, for PDF and SVG: paths, text runs,
/// gradients and embedded pictures, in the PNG's pixels (x right, y down from the top left).
///
/// captureVectorPage() reads it off the VTK scene the PNG was rendered from, so both show the
/// same figure: every flat renderer's props become items (curves with every vertex of the
/// refined loci, text as text in DejaVu Sans), and every 3D scene's renderer one picture over
/// its viewport, filled in from a rendering at `rasterScale` times the PNG's pixels.
#pragma once

#include <array>
#include <string>
#include <variant>
#include <vector>

#include "compare/image_metric.hpp"
#include "fields/refine.hpp"  // Vec2
#include "figure/provenance.hpp"
#include "kinematics/types.hpp"

class vtkRenderWindow;

namespace loci {

class OffscreenWindow;
struct DrawingNotes;

using Rgb = std::array<double, 3>;  ///< 0–1

struct VectorPath {
  std::vector<Vec2> points;
  bool closed = false;
  bool filled = false;  ///< filled with `colour` (no outline), else stroked
  Rgb colour{0, 0, 0};
  double width = 1;  ///< pixels, when stroked
  std::string role;  ///< "curve", "frame" or empty (SVG class)
};

/// One run of text (one size, one style): its baseline starts at `origin` and runs at
/// `degrees` counter-clockwise from the x axis, as on the page.
struct VectorText {
  std::string text;  ///< UTF-8
  Vec2 origin = Vec2::Zero();
  double size = 15;  ///< pixels
  bool bold = false;
  Rgb colour{0, 0, 0};
  double degrees = 0;
  bool ink = true;          ///< its glyphs drawn: false for a box alone (text.cpp draws a label's
                            ///< boxes before its glyphs, so that none cuts another run's ink)
  bool background = false;  ///< an opaque white box behind it:
  double width = 0, ascent = 0, descent = 0;  ///< its extent from the origin (pixels)
};

/// A gradient over a rectangle: stops[k] at height fractions t[k], 0 at the bottom, or, for a
/// horizontal one, at width fractions, 0 at the left.
struct VectorGradient {
  std::array<double, 4> rect{};  ///< x0, y0 (top), x1, y1 (bottom)
  std::vector<double> t;
  std::vector<Rgb> stops;
  bool horizontal = false;
};

/// A picture over `rect` (x0, y0, x1, y1: its top left and bottom right), of scale × its size.
struct VectorPicture {
  std::array<double, 4> rect{};
  RgbImage pixels;
};

/// What one renderer of the figure draws, clipped to its viewport `clip` (x0, y0, x1, y1).
struct VectorGroup {
  std::array<double, 4> clip{};
  bool background = false;  ///< white over the clip rectangle first
  std::vector<std::variant<VectorPath, VectorText, VectorGradient, VectorPicture>> items;
};

struct VectorPage {
  double width = 0, height = 0;  ///< pixels, the PNG's
  double pixelsPerInch = 150;    ///< the page's size: width / pixelsPerInch inches
  std::string title;             ///< plain text
  Provenance provenance;
  std::vector<VectorGroup> groups;  ///< in drawing order
};

/// The resolution of the page: 150 pixels an inch at scale 1 (a figure 1000 pixels wide is
/// 6.67 inches, text 7–10 pt), `scale` times that for a figure drawn at `scale`.
double pagePixelsPerInch(double figureScale);

/// How many times the PNG's pixels a 3D scene is drawn at for its picture to have 300 dpi.
int rasterScaleFor(double figureScale);

/// The largest drawing OSMesa's llvmpipe makes, in pixels a side.
inline constexpr int kLargestDrawing = 16384;

/// The page of a figure drawn in `window` (rendered), with `notes` from drawing it. The pictures
/// of its scenes are left empty, their rectangles set: fillPictures() fills them.
VectorPage captureVectorPage(vtkRenderWindow* window, const DrawingNotes& notes);

/// Draws the figure's 3D scenes (and only them) again, at `factor` times the pixels, in the
/// window they were drawn in: the same scene, each renderer on the PNG's whole pixels, its
/// text, lines and points `factor` times as large. Returns the picture.
RgbImage drawScenesLarger(OffscreenWindow& window, const DrawingNotes& notes, int factor);

/// Fills the page's pictures from `image`, the figure drawn at `factor` times the PNG's pixels
/// (or the PNG itself, factor 1): each its rectangle times `factor`.
void fillPictures(VectorPage& page, const RgbImage& image, int factor);

/// The page as an SVG document (text as text, pictures as embedded PNGs).
std::string encodeSvg(const VectorPage& page);

/// The page as a PDF document through cairo (text as embedded DejaVu Sans, selectable).
std::string encodePdf(const VectorPage& page);

}  // namespace loci
