/// @file layout.cpp
#include "figure/layout.hpp"

#include <algorithm>

namespace loci {

double figureScale(const Scene& scene) {
  const double panels = static_cast<double>(std::max<std::size_t>(scene.panels.size(), 1));
  return std::min(scene.size[0] / kReferenceWidth,
                  scene.size[1] / (panels * kPanelHeight + kTitleHeight));
}

}  // namespace loci
