/// @file layout.cpp
#include "figure/layout.hpp"

#include <algorithm>

namespace loci {

std::vector<double> rowShares(const Scene& scene, int columns) {
  std::vector<double> rows;
  for (std::size_t k = 0; k < scene.panels.size(); ++k) {
    if (k % static_cast<std::size_t>(columns) == 0) rows.push_back(0);
    rows.back() = std::max(rows.back(), scene.panels[k].height);
  }
  double total = 0;
  for (double r : rows) total += r;
  for (double& r : rows) r /= total;
  return rows;
}

namespace {

/// The shorter side of the smallest panel in `columns` columns, the title band 100 pixels at
/// the width's scale.
double smallestSide(const Scene& scene, int columns) {
  const double under = scene.size[1] - kTitleHeight * scene.size[0] / kReferenceWidth;
  double side = scene.size[0] / static_cast<double>(columns);
  for (double share : rowShares(scene, columns)) side = std::min(side, share * under);
  return side;
}

}  // namespace

int panelColumns(const Scene& scene) {
  const int most = std::min<int>(3, static_cast<int>(scene.panels.size()));
  int best = 1;
  for (int c = 2; c <= most; ++c)
    if (smallestSide(scene, c) >= 1.2 * smallestSide(scene, best)) best = c;
  return best;
}

std::vector<std::array<double, 4>> panelCells(const Scene& scene, double band) {
  const int columns = panelColumns(scene);
  const std::vector<double> rows = rowShares(scene, columns);
  const double under = 1 - band / scene.size[1];
  std::vector<std::array<double, 4>> cells;
  double top = under;
  for (std::size_t k = 0; k < scene.panels.size(); ++k) {
    const std::size_t row = k / static_cast<std::size_t>(columns);
    const double height = under * rows[row];
    const double c = static_cast<double>(k % static_cast<std::size_t>(columns));
    cells.push_back({c / columns, top - height, (c + 1) / columns, top});
    if ((k + 1) % static_cast<std::size_t>(columns) == 0) top -= height;
  }
  return cells;
}

double figureScale(const Scene& scene) {
  double scale = scene.size[0] / kReferenceWidth;
  // Row k gets share_k of what the title band leaves: share_k (H − 100 s) ≥ 300 s.
  for (double share : rowShares(scene, panelColumns(scene)))
    scale = std::min(scale, share * scene.size[1] / (kPanelHeight + kTitleHeight * share));
  return std::max(scale, kSmallestScale);
}

double shortestPanel(const Scene& scene) {
  const std::vector<double> rows = rowShares(scene, panelColumns(scene));
  return *std::min_element(rows.begin(), rows.end()) *
         (scene.size[1] - kTitleHeight * figureScale(scene));
}

double heightNeeded(const Scene& scene, double scale) {
  const std::vector<double> rows = rowShares(scene, panelColumns(scene));
  const double smallest = *std::min_element(rows.begin(), rows.end());
  return scale * (kPanelHeight + kTitleHeight * smallest) / smallest;
}

}  // namespace loci
