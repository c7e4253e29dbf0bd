/// @file overlays.cpp
#include "render/overlays.hpp"

#include <algorithm>
#include <cstdio>

#include "figure/ticks.hpp"
#include "kinematics/path.hpp"

namespace loci {

PanelOverlays panelOverlays(const Panel& panel, const Scene& scene) {
  PanelOverlays o;
  // Marks and a path's rows (t first) of the scene's coordinates (scene_file.cpp).
  const std::size_t n = scene.coordinates().size();
  const std::vector<double> marks = panel.numbers(kMarksKey.key, {});
  for (std::size_t k = 0; k + n <= marks.size(); k += n)
    o.marks.push_back(Eigen::Map<const PoseVector>(&marks[k], static_cast<Eigen::Index>(n)));
  const std::vector<double> path = panel.numbers(kPathKey.key, {});
  for (std::size_t k = 0; k + 1 + n <= path.size(); k += 1 + n)
    o.path.push_back(
        {path[k], Eigen::Map<const PoseVector>(&path[k + 1], static_cast<Eigen::Index>(n))});
  if (o.path.size() < 2) return o;
  if (scene.paperFamily()) {
    std::vector<PathRow> rows;
    for (const PoseRow& r : o.path) rows.push_back({r.t, Vec3(r.coordinates.head<3>())});
    for (const PathCrossing& x : pathCrossings(scene.manipulator, *scene.parametrisation, rows))
      o.crossings.push_back({x.t, x.anglesDeg, x.touch});
  } else {
    o.crossings = poseCrossings(*scene.mechanism, *scene.parametrisation, o.path);
  }
  return o;
}

std::string poseText(const PoseVector& coordinates, const std::vector<Quantity>& quantities) {
  std::string text = "(";
  for (Eigen::Index k = 0; k < coordinates.size(); ++k)
    text += (k ? ", " : "") + formatNumber(coordinates[k], "%.6g") +
            (quantities[k].unit == Unit::Degree ? "°" : " mm");
  return text + ")";
}

bool typeIAmong(const std::vector<PoseCrossing>& crossings) {
  return std::any_of(crossings.begin(), crossings.end(),
                     [](const PoseCrossing& c) { return c.reachLeg > 0; });
}

std::string crossingTimes(const std::vector<PoseCrossing>& crossings, std::size_t shown) {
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
