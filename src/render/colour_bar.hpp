/// @file colour_bar.hpp
/// @brief 2D colour keys drawn in pixels of a renderer's viewport: a colour bar that is smooth at
/// any size (a strip of vertex colours), and a legend's swatch.
#pragma once

#include <array>

#include "render/panel_canvas.hpp"

class vtkColorTransferFunction;
class vtkRenderer;

namespace loci {

/// A colour bar over `rect` (x0, y0, x1, y1: pixels from the viewport's bottom left), framed:
/// vertical, `lo` at the bottom and `hi` at the top, or horizontal, `lo` at the left.
void addColourBar(vtkRenderer* renderer, vtkColorTransferFunction* colours, double lo, double hi,
                  std::array<double, 4> rect, const FigureStyle& style, bool horizontal = false);

/// A filled square over `rect` (pixels from the viewport's bottom left).
void addSwatch(vtkRenderer* renderer, const double colour[3], std::array<double, 4> rect);

}  // namespace loci
