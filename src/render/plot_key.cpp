/// @file plot_key.cpp
#include "render/plot_key.hpp"

#include <vtkTextProperty.h>

#include <algorithm>

namespace loci {

std::vector<KeyRow> flowKey(const std::vector<KeyEntry>& entries, const TextStyle& style,
                            double maxWidth, double separation) {
  std::vector<KeyRow> rows;
  const auto newRow = [&] {
    if (rows.empty() || !rows.back().items.empty()) rows.emplace_back();
  };
  for (const KeyEntry& entry : entries) {
    const double width = measureText(entry.text, style)[0];
    if (entry.statement || width > maxWidth) {
      // Rows of its own, one a line of the wrapped words.
      newRow();
      std::string wrapped = wrapText(entry.text, style, maxWidth);
      std::size_t start = 0;
      for (;;) {
        const std::size_t end = wrapped.find('\n', start);
        const std::string line = wrapped.substr(start, end - start);
        const double w = measureText(line, style)[0];
        rows.back().items.push_back({line, entry.colour, 0, w});
        rows.back().width = w;
        rows.emplace_back();
        if (end == std::string::npos) break;
        start = end + 1;
      }
      continue;
    }
    if (rows.empty() ||
        (!rows.back().items.empty() && rows.back().width + separation + width > maxWidth))
      rows.emplace_back();
    KeyRow& row = rows.back();
    const double x = row.items.empty() ? 0 : row.width + separation;
    row.items.push_back({entry.text, entry.colour, x, width});
    row.width = x + width;
  }
  if (!rows.empty() && rows.back().items.empty()) rows.pop_back();
  return rows;
}

void drawKey(vtkRenderer* renderer, const std::vector<KeyRow>& rows, const TextStyle& style,
             const Anchor& anchor, double dy, std::optional<double> left) {
  const double pitch = 1.3 * measureText("0", style)[1];
  for (std::size_t n = 0; n < rows.size(); ++n) {
    const double rowDy = dy + pitch * static_cast<double>(rows.size() - 1 - n);
    for (const KeyItem& item : rows[n].items) {
      const TextStyle coloured{style.size, style.bold, item.colour.data(), style.background};
      addText(renderer, item.text, coloured, anchor, VTK_TEXT_LEFT, VTK_TEXT_BOTTOM,
              (left ? *left : -0.5 * rows[n].width) + item.x, rowDy);
    }
  }
}

}  // namespace loci
