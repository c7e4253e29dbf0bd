/// @file surface_declaration.cpp
/// @brief What scene files say of the `surface` panel kind (drawn by render/surface_panel.cpp):
/// its keys and their checks.
#include <algorithm>
#include <array>

#include "figure/panel_declarations.hpp"
#include "figure/ticks.hpp"

namespace loci {
namespace {

constexpr std::array kSurfaceKeys{
    SceneKey{"panels", "mesh", KeyType::Integer, "(from the panel's size)",
             "Surface panels: vertices along each side of the drawn surface, 2 to 1001. By "
             "default one every 3 pixels of the plot's side, and more along an axis where the "
             "flat cells between them would stray half a pixel from the surface, up to four "
             "times the vertices; the surface is evaluated exactly at its vertices, whatever the "
             "plane's sampling (`step`), which the level curves keep."},
};

void checkSurface(const Panel& panel, const PanelProblem& problem) {
  if (panel.options.contains("mesh"))
    if (const double n = panel.number("mesh", 0);
        !(n >= kMinDisplayVertices && n <= kMaxDisplayVertices))
      problem("mesh", "must be " + formatNumber(kMinDisplayVertices) + " to " +
                          formatNumber(kMaxDisplayVertices) + " vertices, got " + formatNumber(n));
  const bool anySigned = std::any_of(panel.fields.begin(), panel.fields.end(),
                                     [](Field f) { return describe(f).signedAboutZero; });
  if (anySigned && panel.fields.size() != 1)
    problem("fields", "a surface panel draws one determinant, or one to three lengths");
  else if (panel.fields.size() > 3)
    problem("fields", "at most three lengths in one panel");
}

}  // namespace

const PanelDeclaration& surfaceDeclaration() {
  static const PanelDeclaration declaration{
      .name = "surface",
      .meaning =
          "The fields as surfaces over the plane in a 3D plot: one determinant, "
          "colour-mapped about zero with its zero level drawn on it, or one to three "
          "lengths, one colour each, with a legend.",
      .domain = DomainKind::Plane,
      .keys = kSurfaceKeys,
      .check = checkSurface,
  };
  return declaration;
}

}  // namespace loci
