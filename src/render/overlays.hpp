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
#include "figure/panel_declarations.hpp"  // kMarksKey, kPathKey
#include "figure/scene.hpp"
#include "kinematics/mechanism_path.hpp"

namespace loci {

/// Poses in the scene's coordinates (mm and degrees, in the mechanism's order).
struct PanelOverlays {
  std::vector<PoseVector> marks;
  std::vector<PoseRow> path;            ///< empty: no path
  std::vector<PoseCrossing> crossings;  ///< of the path
};

/// The panel's marks and path, and the path's crossings.
PanelOverlays panelOverlays(const Panel& panel, const Scene& scene);

/// A mark's coordinates for a key, each in its unit: "(30°, 130°, 230°)", "(5 mm, 5 mm, 0°)".
std::string poseText(const PoseVector& coordinates, const std::vector<Quantity>& quantities);

/// "t = 0.5, 1.25" for a key: the crossings' times, at most `shown` of them.
std::string crossingTimes(const std::vector<PoseCrossing>& crossings, std::size_t shown = 4);

/// Whether some of `crossings` are type I events (a working mode's boundary of reach).
bool typeIAmong(const std::vector<PoseCrossing>& crossings);

}  // namespace loci
