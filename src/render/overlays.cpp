/// @file overlays.cpp
#include "render/overlays.hpp"

#include <cstdio>

#include "figure/ticks.hpp"

namespace loci {

PanelOverlays panelOverlays(const Panel& panel, const Scene& scene) {
  PanelOverlays o;
  const std::vector<double> marks = panel.numbers(kMarksKey.key, {});
  for (std::size_t k = 0; k + 3 <= marks.size(); k += 3)
    o.marks.emplace_back(marks[k], marks[k + 1], marks[k + 2]);
  const std::vector<double> path = panel.numbers(kPathKey.key, {});
  for (std::size_t k = 0; k + 4 <= path.size(); k += 4)
    o.path.push_back({path[k], Vec3(path[k + 1], path[k + 2], path[k + 3])});
  if (o.path.size() >= 2)
    o.crossings = pathCrossings(scene.manipulator, *scene.parametrisation, o.path);
  return o;
}

std::string poseText(const Vec3& coordinates, const std::vector<Quantity>& quantities) {
  std::string text = "(";
  for (int k = 0; k < 3; ++k)
    text += (k ? ", " : "") + formatNumber(coordinates[k], "%.6g") +
            (quantities[k].unit == Unit::Degree ? "°" : " mm");
  return text + ")";
}

std::string crossingTimes(const std::vector<PathCrossing>& crossings, std::size_t shown) {
  std::string text;
  for (std::size_t k = 0; k < crossings.size() && k < shown; ++k) {
    char t[32];
    std::snprintf(t, sizeof t, "%.4g", crossings[k].t);
    text += (k == 0 ? "t = " : ", ") + std::string(t);
  }
  if (crossings.size() > shown) text += ", …";
  return text;
}

}  // namespace loci
