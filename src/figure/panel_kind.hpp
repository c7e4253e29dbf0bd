/// @file panel_kind.hpp
/// @brief A kind of panel (a surface plot, level curves, ...): what it needs sampled and
/// contoured, its own scene keys and their checks, its memory, and how it draws itself.
///
/// Each kind is one file under render/ and one row of render/panel_kinds.cpp; the scene reader,
/// the schema, the figure pipeline and the memory budget all go through this interface.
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

class vtkRenderer;

namespace loci {

struct Figure;

/// One level set a panel draws: field = level.
struct CurveRequest {
  Field field;
  double level;
  bool operator==(const CurveRequest&) const = default;
};

/// Where a panel is drawn: its viewport in pixels, and the figure's scale (1 for a figure of
/// the reference size; text, lines and margins are multiplied by it).
struct PanelFrame {
  double widthPixels = 0;
  double heightPixels = 0;
  double scale = 1;
  double aspect() const { return widthPixels / heightPixels; }
};

/// Reports a problem with one key of a panel ("" for the panel as a whole).
using PanelProblem = std::function<void(std::string_view key, const std::string& message)>;

class PanelKind {
 public:
  virtual ~PanelKind() = default;

  /// The value of `kind` in scene files.
  virtual std::string_view name() const = 0;
  /// What it draws, for the schema.
  virtual std::string_view meaning() const = 0;
  /// The domain it is drawn over.
  virtual DomainKind domain() const = 0;
  /// Its own keys, besides `kind`, `fields` and `height` (table "panels").
  virtual std::span<const SceneKey> keys() const = 0;

  /// Checks a panel read from a scene file: its fields and its own keys' values.
  virtual void check(const Panel& panel, const PanelProblem& problem) const = 0;

  /// The level sets it draws, contoured and refined before drawing.
  virtual std::vector<CurveRequest> curves(const Panel& panel) const = 0;

  /// The memory (bytes) drawing it takes for a domain of `samples` samples, beyond the
  /// sampled fields themselves; an estimate that errs on the high side.
  virtual double estimateBytes(const Panel& panel, double samples) const = 0;

  /// A short phrase for the figure's default title: "det D", "level curves of L₁".
  virtual std::string titlePhrase(const Panel& panel) const = 0;

  /// Draws the panel into `renderer`, whose viewport is `frame`.
  virtual void draw(vtkRenderer* renderer, const Panel& panel, const Scene& scene,
                    const Figure& figure, const PanelFrame& frame) const = 0;
};

/// The panel kinds a scene may use (render/panel_kinds.cpp has loci's own).
using PanelKinds = std::span<const PanelKind* const>;

}  // namespace loci
