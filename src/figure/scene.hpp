/// @file scene.hpp
/// @brief What one figure shows: the manipulator, the parametrisation, the domain sampled and
/// the panels. Plain data, read from a scene file (io/scene_file.hpp) and drawn by
/// render/figure.hpp.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "fields/plane.hpp"
#include "fields/volume.hpp"
#include "figure/panel.hpp"
#include "kinematics/families/spherical_3ups.hpp"
#include "kinematics/manipulator.hpp"
#include "kinematics/mechanism.hpp"
#include "kinematics/parametrisation.hpp"

namespace loci {

/// A plane (two free coordinates, one fixed) or a volume (three free coordinates).
enum class DomainKind { Plane, Volume };
using Domain = std::variant<Plane, Volume>;

inline DomainKind kindOf(const Domain& d) {
  return std::holds_alternative<Plane>(d) ? DomainKind::Plane : DomainKind::Volume;
}

/// Diverging colour maps for determinant surfaces, both legible with colour blindness:
/// Moreland's cool-warm (blue–white–red, VTK's diverging colour space) and ColorBrewer's
/// purple–orange (PuOr).
enum class ColourMap { CoolWarm, PurpleOrange };

/// A file a figure reads besides its scene and manipulator files, as its provenance names it.
struct SceneInput {
  std::string key;     ///< where the scene names it: "panels[1].path"
  std::string file;    ///< the file, as the scene's directory and the name give it
  std::string sha256;  ///< of its bytes
};

struct Scene {
  std::string file;        ///< the scene file, as given
  std::string name;        ///< the file's stem: NAME.toml → NAME.png
  std::string fileSha256;  ///< of the scene file's bytes, for the figure's provenance
  std::string title;       ///< empty: made from the panels, the domain and the parametrisation
  /// The design drawn, of any family; the paper's by default.
  std::shared_ptr<const Mechanism> mechanism = makeSpherical3Ups(paperManipulator());
  /// Its geometry when it is of the paper's family (spherical-3ups), which some panels' keys
  /// (`lengths`, `modes`, paths) and the paper's kernels use; the paper's otherwise.
  Manipulator manipulator = paperManipulator();
  std::string manipulatorFile;    ///< where it was read from; empty for the paper's
  std::string manipulatorSha256;  ///< of that file's bytes; empty for the paper's
  const Parametrisation* parametrisation = &defaultParametrisation();
  Domain domain = Plane{};
  std::vector<Panel> panels;
  std::array<int, 2> size{1000, 1400};  ///< image width, height in pixels
  ColourMap colourMap = ColourMap::CoolWarm;
  bool equalAspect = true;            ///< contour panels: one degree the same length on both axes
  std::vector<SceneInput> pathFiles;  ///< the panels' path CSV files, in the panels' order

  const Plane& plane() const { return std::get<Plane>(domain); }
  /// Whether the design is of the paper's family.
  bool paperFamily() const { return paperDesignOf(*mechanism) != nullptr; }
  /// The design's pose coordinates, in its order, in the scene's convention.
  std::vector<Quantity> coordinates() const { return mechanism->coordinates(*parametrisation); }
};

}  // namespace loci
