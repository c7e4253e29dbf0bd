/// @file overlays.hpp
/// @brief What a panel may draw over its loci: marked poses (`marks`) and a planned path
/// (`path`, a CSV file) with its crossings of det D_ω = 0. Contour and isosurface panels have
/// these keys; the scene reader checks that the poses lie in the panel's domain.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "figure/panel.hpp"
#include "figure/scene.hpp"
#include "figure/scene_key.hpp"
#include "kinematics/path.hpp"

namespace loci {

inline constexpr SceneKey kMarksKey{
    "panels", "marks", KeyType::TripleList, "[]",
    "Contour and isosurface panels: poses to mark, each [q1, q2, q3] in the scene's coordinates "
    "(degrees), in the panel's plane (or volume)."};
inline constexpr SceneKey kMarkLabelsKey{
    "panels", "labels", KeyType::StringList, "[]",
    "Contour and isosurface panels: a label for each of the `marks` (markup), drawn beside it "
    "and in the key; without it the marks are numbered 1, 2, …"};
inline constexpr SceneKey kPathKey{
    "panels", "path", KeyType::PathFile, "(none)",
    "Contour and isosurface panels: a path to draw, a CSV file `t,theta1,theta2,theta3` (the "
    "scene's coordinates; as for `loci path`), relative to the scene file; its crossings of "
    "det D_ω = 0 are marked. On a plane it must lie in the plane."};

struct PanelOverlays {
  std::vector<Vec3> marks;              ///< degrees
  std::vector<PathRow> path;            ///< empty: no path
  std::vector<PathCrossing> crossings;  ///< of the path
};

/// Checks `labels` against `marks`: one label each, none empty.
void checkMarkLabels(const Panel& panel,
                     const std::function<void(std::string_view, const std::string&)>& problem);

/// The panel's marks and path, and the path's crossings.
PanelOverlays panelOverlays(const Panel& panel, const Scene& scene);

/// "t = 0.5, 1.25" for a key: the crossings' times, at most `shown` of them.
std::string crossingTimes(const std::vector<PathCrossing>& crossings, std::size_t shown = 4);

}  // namespace loci
