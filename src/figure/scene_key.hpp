/// @file scene_key.hpp
/// @brief One key of the scene schema: where it lives, its type, its default and its meaning.
/// The scene file reader, `loci schema` and scenes/README.md all read the schema's rows; panel
/// kinds declare their own keys as rows of the same form.
#pragma once

#include <string_view>

namespace loci {

/// The TOML type a key must have.
enum class KeyType {
  String,
  Number,
  Integer,
  NumberPair,
  IntegerPair,
  NumberTriple,
  NumberOrPair,    ///< one number for both, or two
  NumberOrTriple,  ///< one number for all three, or three
  StringList,
  NumberList,
  PoseList,  ///< [[q1, q2, …], ...]: poses of the scene's coordinates, kept flat
  PathFile,  ///< a path CSV file's name, relative to the scene file; kept as its rows, flat
  Boolean,
  Table,
  TableArray
};

/// "string", "[number, number]", ... as the schema prints it.
std::string_view typeText(KeyType t);

struct SceneKey {
  std::string_view table;  ///< "" for the top level, "plane", "volume", or "panels"
  std::string_view key;
  KeyType type;
  std::string_view defaultValue;  ///< as written in TOML; "required" when there is none
  std::string_view meaning;
};

}  // namespace loci
