/// @file panel_declarations.cpp
/// @brief The table of panel kinds' declarations. A new kind is one file here that defines its
/// declaration, one under render/ that draws it, and one row in each table.
#include "figure/panel_declarations.hpp"

#include <array>

namespace loci {

PanelDeclarations panelDeclarations() {
  static const std::array kinds{
      &surfaceDeclaration(),
      &contourDeclaration(),
      &isosurfaceDeclaration(),
  };
  return kinds;
}

}  // namespace loci
