/// @file isosurface_declaration.cpp
/// @brief What scene files say of the `isosurface` panel kind (drawn by
/// render/isosurface_panel.cpp): its keys, their checks, and the space it draws in.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "figure/panel_declarations.hpp"
#include "figure/ticks.hpp"

namespace loci {
namespace {

constexpr std::array kIsosurfaceKeys{
    SceneKey{"panels", "space", KeyType::String, "\"coordinates\"",
             "Isosurface panels: `coordinates`, the surface over the volume's coordinates "
             "(degrees; mm for positions), or `lengths`, the same surface at the actuator lengths "
             "(L1, L2, L3) of its poses, in mm (joint space; the paper's family)."},
    SceneKey{"panels", "azimuth", KeyType::Number, "37.5",
             "Isosurface panels: the camera's azimuth (degrees) about the third axis, from the "
             "side of the second axis's low end towards the first axis's high end."},
    SceneKey{"panels", "elevation", KeyType::Number, "28",
             "Isosurface panels: the camera's elevation (degrees) above the plane of the first "
             "two axes; −85 to 85."},
    SceneKey{"panels", "cut_point", KeyType::NumberTriple, "(no cut)",
             "Isosurface panels: a point of a plane that cuts the surface open, in the drawn "
             "space's coordinates, in the volume's order (degrees; mm for positions and for "
             "`lengths`); with `cut_normal`."},
    SceneKey{"panels", "cut_normal", KeyType::NumberTriple, "(no cut)",
             "Isosurface panels: the cutting plane's normal; the part of the surface on the side "
             "it points to is cut away, showing the inside."},
    kMarksKey,
    kMarkLabelsKey,
    kPathKey,
};

void checkIsosurface(const Panel& panel, const PanelProblem& problem) {
  checkMarkLabels(panel, problem);
  if (panel.fields.size() != 1 || panel.fields[0] != Field::DetDOmega)
    problem("fields",
            "an isosurface panel draws [\"det_D_omega\"], the manipulator's own "
            "singularities");
  if (const std::string space = panel.text("space", "coordinates");
      space != "coordinates" && space != "lengths")
    problem("space", "expected coordinates or lengths, got '" + space + "'");
  if (const double e = panel.number("elevation", 28); !(e >= -85 && e <= 85))
    problem("elevation", "must be −85 to 85 degrees, got " + formatNumber(e));
  const bool point = panel.options.contains("cut_point"),
             normal = panel.options.contains("cut_normal");
  if (point != normal)
    problem(point ? "cut_point" : "cut_normal", "a cut takes both cut_point and cut_normal");
  if (normal) {
    const std::vector<double> n = panel.numbers("cut_normal", {});
    if (!(std::abs(n[0]) + std::abs(n[1]) + std::abs(n[2]) > 0))
      problem("cut_normal", "must not be zero");
  }
}

/// `space = "lengths"`: the surface at the actuator lengths of its poses.
LevelSetSpace isosurfaceSpace(const Panel& panel) {
  return panel.text("space", "coordinates") == "lengths" ? LevelSetSpace::Lengths
                                                         : LevelSetSpace::Coordinates;
}

}  // namespace

const PanelDeclaration& isosurfaceDeclaration() {
  static const PanelDeclaration declaration{
      .name = "isosurface",
      .meaning =
          "The singularity surface det D_ω = 0 over a volume, every vertex refined onto "
          "it, in a labelled 3D box: its side facing det D_ω > 0 in the colour map's warm "
          "colour, the other in its cool one, and as tubes the curves where det D_ω "
          "touches zero without changing sign; with working modes, within the mode's reach, "
          "its boundary det C = 0 (type I) beside it; or, with `space = \"lengths\"`, the "
          "same surface at the actuator lengths of its poses, its sides told apart by where "
          "the two assembly modes that meet on it exist.",
      .domain = DomainKind::Volume,
      .keys = kIsosurfaceKeys,
      .check = checkIsosurface,
      .levelSetSpace = isosurfaceSpace,
  };
  return declaration;
}

}  // namespace loci
