/// @file scene_file.hpp
/// @brief Scene files: TOML declaring one figure. The schema is declared once: the keys common
/// to every scene in sceneSchema(), and each panel kind's own keys in its declaration
/// (PanelDeclaration::keys, figure/panel_declarations.hpp);
/// the parser, `loci schema` and scenes/README.md all come from them.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "figure/panel_kind.hpp"
#include "figure/scene.hpp"
#include "figure/scene_key.hpp"

namespace loci {

/// The keys common to every scene: the top level, [plane], [volume], and the keys of every
/// [[panels]] table whatever its kind.
std::span<const SceneKey> sceneSchema();

/// The schema as the Markdown table of scenes/README.md: the common keys, then each kind's.
std::string sceneSchemaMarkdown(PanelDeclarations kinds);

/// A scene as read, and what the reader noticed without refusing it (a step that does not
/// divide its range), one sentence each, naming the file.
struct LoadedScene {
  Scene scene;
  std::vector<std::string> notes;
};

/// Reads and validates a scene file whose panels are of the kinds declared in `kinds`
/// (Panel::declaration; Panel::kind stays null). Throws InputError listing every problem, each
/// with file:line:column and the key's path.
LoadedScene loadSceneFile(const std::filesystem::path& file, PanelDeclarations kinds);

/// The same for the contents `text` of a file called `file` (its `manipulator` key, if any, is
/// still read from disk, relative to `file`).
LoadedScene parseSceneText(std::string_view text, const std::filesystem::path& file,
                           PanelDeclarations kinds);

/// The same with the renderer's kinds, read by their declarations: each panel's `kind` is set
/// too, ready to be drawn.
LoadedScene loadSceneFile(const std::filesystem::path& file, PanelKinds kinds);
LoadedScene parseSceneText(std::string_view text, const std::filesystem::path& file,
                           PanelKinds kinds);

}  // namespace loci
