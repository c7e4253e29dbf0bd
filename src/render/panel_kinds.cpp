/// @file panel_kinds.cpp
/// @brief The table of panel kinds. A new kind is one file under render/ that defines its
/// accessor, and one row here.
#include "render/panel_kinds.hpp"

#include <array>

namespace loci {

// Each defined in the file named after it.
const PanelKind& surfacePanelKind();     // surface_panel.cpp
const PanelKind& contourPanelKind();     // contour_panel.cpp
const PanelKind& isosurfacePanelKind();  // isosurface_panel.cpp

PanelKinds panelKinds() {
  static const std::array kinds{
      &surfacePanelKind(),
      &contourPanelKind(),
      &isosurfacePanelKind(),
  };
  return kinds;
}

const PanelKind* findPanelKind(std::string_view name) {
  for (const PanelKind* kind : panelKinds())
    if (kind->name() == name) return kind;
  return nullptr;
}

}  // namespace loci
