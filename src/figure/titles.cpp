/// @file titles.cpp
#include "figure/titles.hpp"

#include <algorithm>

#include "figure/panel_kind.hpp"
#include "figure/ticks.hpp"

namespace loci {

std::string planeLabel(const Plane& p, const Parametrisation& c) {
  const auto label = [&](int axis) { return std::string(c.coordinates[axis].label); };
  return "over (" + label(p.uAxis()) + ", " + label(p.vAxis()) + ") at " + label(p.fixedAxis) +
         " = " + formatNumber(p.fixedDeg) + "°";
}

std::string coordinateAxisLabel(const Parametrisation& c, int axis) {
  return std::string(c.coordinates[axis].label) + " (deg)";
}

std::string defaultTitle(const Scene& scene) {
  // Each panel's phrase once, in panel order: "det D, level curves of L₁ and L₂ = …".
  std::vector<std::string> phrases;
  for (const Panel& panel : scene.panels) {
    const std::string phrase = panel.kind->titlePhrase(panel);
    if (std::find(phrases.begin(), phrases.end(), phrase) == phrases.end())
      phrases.push_back(phrase);
  }
  std::string what;
  for (std::size_t k = 0; k < phrases.size(); ++k)
    what += (k == 0 ? "" : k + 1 == phrases.size() ? " and " : ", ") + phrases[k];
  const std::string where = std::holds_alternative<Plane>(scene.domain)
                                ? planeLabel(scene.plane(), *scene.parametrisation)
                                : "over the volume of coordinates";
  return what + " " + where + ", " + std::string(scene.parametrisation->name);
}

}  // namespace loci
