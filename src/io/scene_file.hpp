/// @file scene_file.hpp
/// @brief Scene files: TOML declaring one figure. The schema is declared once, in
/// sceneSchema(); the parser, `loci schema` and scenes/README.md all come from it.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "fields/scene.hpp"

namespace loci {

/// The TOML type a key must have.
enum class KeyType {
  String,
  Number,
  Integer,
  NumberPair,
  IntegerPair,
  StringList,
  NumberList,
  Table,
  TableArray
};

/// One key of the schema: where it lives, its type, its default and its meaning.
struct SceneKey {
  std::string_view table;  ///< "" for the top level, "plane", or "panels" (each [[panels]])
  std::string_view key;
  KeyType type;
  std::string_view defaultValue;  ///< as written in TOML; "required" when there is none
  std::string_view meaning;
};

std::span<const SceneKey> sceneSchema();

/// The schema as the Markdown table of scenes/README.md.
std::string sceneSchemaMarkdown();

/// Reads and validates a scene file. Throws InputError listing every problem, each with
/// file:line:column and the key's path.
Scene loadSceneFile(const std::filesystem::path& file);

/// The same for the contents `text` of a file called `file` (its `manipulator` key, if any, is
/// still read from disk, relative to `file`).
Scene parseSceneText(std::string_view text, const std::filesystem::path& file);

}  // namespace loci
