/// @file plot_key.hpp
/// @brief A plot's key: entries (a glyph and words in the colour they are drawn in) and
/// statements (sentences the picture alone cannot say, in black), flowed into rows as wide as the
/// room over the plot allows and drawn centred over it, outside the plot's frame.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "render/text.hpp"

class vtkRenderer;

namespace loci {

struct KeyEntry {
  std::string text;  ///< markup, its glyph first: "━ L_{1}", "○ 1: (30°, 130°, 230°)"
  std::array<double, 3> colour{0, 0, 0};
  bool statement = false;  ///< a sentence: rows of its own, wrapped to the room
};

/// One run of a key row: an entry's text (or one line of a statement) at `x` pixels from the
/// row's left end.
struct KeyItem {
  std::string text;
  std::array<double, 3> colour{0, 0, 0};
  double x = 0;
  double width = 0;
};

struct KeyRow {
  std::vector<KeyItem> items;
  double width = 0;
};

/// The entries in rows of at most `maxWidth` pixels: entries side by side, `separation` pixels
/// apart, in their order; a statement, or an entry wider than the room, wrapped onto rows of its
/// own.
std::vector<KeyRow> flowKey(const std::vector<KeyEntry>& entries, const TextStyle& style,
                            double maxWidth, double separation);

/// The height of `rows` rows of text of `lineHeight` (measureText's height of one line): rows
/// 1.3 lines apart, room for a subscript over the next row's capitals (as text.cpp's lines).
inline double keyHeight(std::size_t rows, double lineHeight) {
  return rows == 0 ? 0.0 : lineHeight + static_cast<double>(rows - 1) * 1.3 * lineHeight;
}

/// Draws the rows, each centred on the anchor's x (or, given `left`, starting `left` pixels
/// right of it), the last row's bottom `dy` pixels above the anchor and the others stacked
/// above it.
void drawKey(vtkRenderer* renderer, const std::vector<KeyRow>& rows, const TextStyle& style,
             const Anchor& anchor, double dy, std::optional<double> left = std::nullopt);

}  // namespace loci
