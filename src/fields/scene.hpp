/// @file scene.hpp
/// @brief What one figure shows: the manipulator, the plane, the fields and the panels.
/// Plain data, read from a scene file (io/scene_file.hpp) and drawn by render/figure.hpp.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "fields/field.hpp"
#include "fields/plane.hpp"
#include "kinematics/manipulator.hpp"
#include "kinematics/parametrisation.hpp"

namespace loci {

/// `surface`: the fields as surfaces over the plane in one 3D plot (one determinant, colour-
/// mapped, with its zero level drawn on it; or several lengths, one colour each, with a
/// legend). `contour`: the level curves of one field at the given levels, in 2D.
enum class PanelKind { Surface, Contour };

struct Panel {
  PanelKind kind = PanelKind::Surface;
  std::vector<Field> fields;   ///< surface: one or more; contour: exactly one
  std::vector<double> levels;  ///< contour only
  double height = 1;           ///< share of the figure's height, relative to the other panels
};

/// Diverging colour maps for determinant surfaces, both legible with colour blindness:
/// Moreland's cool-warm (blue–white–red, VTK's diverging colour space) and ColorBrewer's
/// purple–orange (PuOr).
enum class ColourMap { CoolWarm, PurpleOrange };

struct Scene {
  std::string file;   ///< the scene file, as given
  std::string name;   ///< the file's stem: NAME.toml → NAME.png
  std::string title;  ///< empty: made from the panels, the plane and the convention
  Manipulator manipulator = paperManipulator();
  std::string manipulatorFile;  ///< where it was read from; empty for the paper's
  const Parametrisation* convention = &defaultParametrisation();
  Plane plane;
  std::vector<Panel> panels;
  std::array<int, 2> size{1000, 1400};  ///< image width, height in pixels
  ColourMap colourMap = ColourMap::CoolWarm;
};

}  // namespace loci
