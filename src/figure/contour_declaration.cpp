/// @file contour_declaration.cpp
/// @brief What scene files say of the `contour` panel kind (drawn by render/contour_panel.cpp):
/// its keys and their checks.
#include <array>
#include <string>
#include <vector>

#include "figure/panel_declarations.hpp"

namespace loci {
namespace {

constexpr std::array kContourKeys{
    SceneKey{"panels", "levels", KeyType::NumberList, "[0]",
             "Contour panels: the levels drawn, in the field's unit (mm⁶, mm); 1 to 16. Several "
             "levels are labelled on their curves."},
    kMarksKey,
    kMarkLabelsKey,
    kPathKey,
};

void checkContour(const Panel& panel, const PanelProblem& problem) {
  checkMarkLabels(panel, problem);
  const std::vector<double> levels = panel.numbers("levels", kContourDefaultLevels);
  if (panel.fields == std::vector<Field>{Field::L1, Field::L2, Field::L3}) {
    if (levels.size() != 3)
      problem("levels",
              "with fields = [\"L1\", \"L2\", \"L3\"], one length each: three "
              "levels (mm), got " +
                  std::to_string(levels.size()));
    else if (!(levels[0] > 0 && levels[1] > 0 && levels[2] > 0))
      problem("levels", "with fields = [\"L1\", \"L2\", \"L3\"], lengths > 0 mm");
    return;
  }
  if (panel.fields.size() != 1)
    problem("fields",
            "a contour panel draws one field, or the three lengths [\"L1\", \"L2\", "
            "\"L3\"] (one level each)");
  if (levels.empty())
    problem("levels", "at least one level");
  else if (levels.size() > 16)
    problem("levels", "at most 16 levels");
}

}  // namespace

const PanelDeclaration& contourDeclaration() {
  static const PanelDeclaration declaration{
      .name = "contour",
      .meaning =
          "The level curves of one field in the plane, at the panel's `levels`, every "
          "vertex refined onto the exact curve; or, with fields = [\"L1\", \"L2\", \"L3\"] "
          "and three levels, each length at its own and the points where all three meet "
          "(the orientations with those lengths in the plane), numbered as `loci fk` "
          "numbers them.",
      .domain = DomainKind::Plane,
      .keys = kContourKeys,
      .check = checkContour,
  };
  return declaration;
}

}  // namespace loci
