/// @file layout.cpp
#include "figure/layout.hpp"

#include <algorithm>

namespace loci {

double figureScale(const Scene& scene) {
  double total = 0;
  for (const Panel& panel : scene.panels) total += panel.height;
  double scale = scene.size[0] / kReferenceWidth;
  // Panel k gets share_k of what the title band leaves: share_k (H − 100 s) ≥ 300 s.
  for (const Panel& panel : scene.panels) {
    const double share = panel.height / total;
    scale = std::min(scale, share * scene.size[1] / (kPanelHeight + kTitleHeight * share));
  }
  return scale;
}

double heightNeeded(const Scene& scene, double scale) {
  double total = 0, smallest = 1;
  for (const Panel& panel : scene.panels) total += panel.height;
  for (const Panel& panel : scene.panels) smallest = std::min(smallest, panel.height / total);
  return scale * (kPanelHeight + kTitleHeight * smallest) / smallest;
}

}  // namespace loci
