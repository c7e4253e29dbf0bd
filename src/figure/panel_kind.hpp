/// @file panel_kind.hpp
/// @brief A kind of panel (a surface plot, level curves, ...): its declaration (what scene files
/// say of it: name, meaning, domain, its own keys and their checks), and the kind itself: what
/// it needs sampled and contoured, its memory, and how it draws itself.
///
/// Each kind is declared in one file under figure/ (figure/panel_declarations.hpp: no VTK, so
/// the scene reader and the schema need no renderer) and drawn by one file under render/, each
/// one row of its table; the scene reader and the schema go through the declaration, the figure
/// pipeline and the memory budget through the kind.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fields/field.hpp"
#include "figure/panel.hpp"
#include "figure/scene.hpp"
#include "figure/scene_key.hpp"

namespace loci {

struct Figure;
class PanelCanvas;

/// One level set a panel draws: field = level.
struct CurveRequest {
  Field field;
  double level;
  bool operator==(const CurveRequest&) const = default;
};

/// Where a panel draws the level sets it asks for: in the domain's coordinates (degrees), or at
/// the actuator lengths (L1, L2, L3) of their poses, in mm (joint space).
enum class LevelSetSpace { Coordinates, Lengths };

/// Reports a problem with one key of a panel ("" for the panel as a whole).
using PanelProblem = std::function<void(std::string_view key, const std::string& message)>;

/// What scene files say of a kind of panel.
struct PanelDeclaration {
  std::string_view name;           ///< the value of `kind` in scene files
  std::string_view meaning;        ///< what it draws, for the schema
  DomainKind domain;               ///< the domain it is drawn over
  std::span<const SceneKey> keys;  ///< its own keys, besides `kind`, `fields` and `height`
  /// Checks a panel read from a scene file: its fields and its own keys' values.
  void (*check)(const Panel& panel, const PanelProblem& problem);
  /// Where it draws its level sets; nullptr: in the coordinates. The figure holds its level
  /// sets where its panels draw them (and `--data` writes them so), so a scene's panels must
  /// agree.
  LevelSetSpace (*levelSetSpace)(const Panel& panel) = nullptr;

  LevelSetSpace spaceOf(const Panel& panel) const {
    return levelSetSpace ? levelSetSpace(panel) : LevelSetSpace::Coordinates;
  }
};

/// The declarations a scene may use (figure/panel_declarations.hpp has loci's own).
using PanelDeclarations = std::span<const PanelDeclaration* const>;

class PanelKind {
 public:
  virtual ~PanelKind() = default;

  /// What scene files say of it.
  virtual const PanelDeclaration& declaration() const = 0;
  /// The value of `kind` in scene files.
  std::string_view name() const { return declaration().name; }

  /// The level sets it draws, contoured and refined before drawing: curves over a plane,
  /// surfaces over a volume.
  virtual std::vector<CurveRequest> curves(const Panel& panel) const = 0;

  /// Where it draws them (PanelDeclaration::levelSetSpace).
  LevelSetSpace levelSetSpace(const Panel& panel) const { return declaration().spaceOf(panel); }

  /// The memory (bytes) drawing it takes for a domain of `samples` samples in a figure of
  /// `pixels` pixels, beyond the sampled fields themselves; an estimate that errs on the high
  /// side.
  virtual double estimateBytes(const Panel& panel, double samples, double pixels) const = 0;

  /// A short phrase (markup) for the figure's default title: "det D", "level curves of L_{1}".
  virtual std::string titlePhrase(const Panel& panel, const Mechanism& mechanism) const = 0;

  /// What the panel must say in words, because its picture alone would mislead (a level the
  /// field never reaches, a design singular everywhere): markup, one sentence each. Drawn
  /// inside the panel by draw() and printed on stderr.
  virtual std::vector<std::string> statements(const Panel& panel, const Scene& scene,
                                              const Figure& figure) const {
    (void)panel, (void)scene, (void)figure;
    return {};
  }

  /// Whether it draws a 3D scene, which PDF and SVG embed as a picture (drawn again at 300 dpi
  /// where the PNG has less), rather than flat props drawn as vectors.
  virtual bool drawsAPicture() const { return false; }

  /// Draws the panel onto `canvas`, its part of the figure.
  virtual void draw(PanelCanvas& canvas, const Panel& panel, const Scene& scene,
                    const Figure& figure) const = 0;
};

/// The panel kinds a scene may use (render/panel_kinds.cpp has loci's own).
using PanelKinds = std::span<const PanelKind* const>;

}  // namespace loci
