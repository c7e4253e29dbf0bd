/// @file panel_declarations.hpp
/// @brief The declarations of loci's panel kinds (figure/panel_kind.hpp): what scene files say
/// of each, one file each (figure/NAME_declaration.cpp) and one row of the table
/// (panel_declarations.cpp). No VTK: the scene reader and `loci schema` read them without the
/// renderer, which draws each kind in render/NAME_panel.cpp.
#pragma once

#include <vector>

#include "figure/panel_kind.hpp"
#include "figure/scene_key.hpp"

namespace loci {

/// Every panel kind's declaration, in the order the schema lists them.
PanelDeclarations panelDeclarations();

// Each defined in the file named after it.
const PanelDeclaration& surfaceDeclaration();     // surface_declaration.cpp
const PanelDeclaration& contourDeclaration();     // contour_declaration.cpp
const PanelDeclaration& isosurfaceDeclaration();  // isosurface_declaration.cpp

/// A contour panel's levels when its scene gives none (the schema says "[0]"): the zero set.
inline const std::vector<double> kContourDefaultLevels{0.0};

/// Keys that contour and isosurface panels share: marks and a path drawn over the loci
/// (render/overlays.hpp draws them; the scene reader checks that their poses lie in the domain).
inline constexpr SceneKey kMarksKey{
    "panels", "marks", KeyType::PoseList, "[]",
    "Contour and isosurface panels: poses to mark, each the mechanism's coordinates in their "
    "order ([q1, q2, q3] for the paper's family, [x, y, z, θ1, θ2, θ3] for a hexapod; degrees, "
    "mm for positions), in the panel's plane (or volume)."};
inline constexpr SceneKey kMarkLabelsKey{
    "panels", "labels", KeyType::StringList, "[]",
    "Contour and isosurface panels: a label for each of the `marks` (markup), drawn beside it "
    "and in the key; without it the marks are numbered 1, 2, …"};
inline constexpr SceneKey kPathKey{
    "panels", "path", KeyType::PathFile, "(none)",
    "Contour and isosurface panels: a path to draw, a CSV file of t and the scene's coordinates "
    "(`t,theta1,theta2,theta3`; another family's own, `t,x,y,phi`; as for `loci path`), "
    "relative to the scene file; its crossings of det D_ω = 0 are marked. It must keep every "
    "coordinate the domain holds fixed at its value (on a plane, lie in the plane)."};

/// Checks `labels` against `marks`: one label each, none empty.
void checkMarkLabels(const Panel& panel, const PanelProblem& problem);

/// The vertices a side of a surface panel's drawn mesh may have (its key `mesh`;
/// render/surface_mesh.hpp).
constexpr int kMinDisplayVertices = 2, kMaxDisplayVertices = 1001;

}  // namespace loci
