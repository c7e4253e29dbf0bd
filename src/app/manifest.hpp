/// @file manifest.hpp
/// @brief A batch's manifest: which scenes of which list it rendered, the files it wrote and
/// their SHA-256s (JSON). Each shard of a batch writes one; `loci merge-manifests` reads them
/// back and proves that every scene of the list was rendered exactly once.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "batch/shard.hpp"

namespace loci {

struct ManifestOutput {
  std::string file;  ///< relative to the manifest's directory
  std::string sha256;
};

struct ManifestScene {
  std::string scene;        ///< the scene file, as given
  std::string name;         ///< its stem, the name of its outputs
  std::string sceneSha256;  ///< empty for a scene that could not be read
  std::string status;       ///< "written", "failed" (while rendering) or "bad" (bad input)
  std::string message;      ///< why, for "failed" and "bad"
  std::vector<ManifestOutput> outputs;
};

struct Manifest {
  std::string version;           ///< of loci
  std::optional<Shard> shard;    ///< none: the whole list in one run (or a merge)
  std::size_t scenesInList = 0;  ///< in the whole list the shards split
  std::string listSha256;        ///< of the list's scene names, sorted, one a line
  std::vector<ManifestScene> scenes;
};

/// The digest that identifies a list of scene files: SHA-256 of their names (NAME.toml,
/// without directories, so machines that mount the scenes elsewhere agree), sorted, one a line.
std::string listDigest(const std::vector<std::string>& sceneFiles);

std::string manifestJson(const Manifest& manifest);

/// Reads a manifest. Throws InputError naming the file when it cannot be read or is not a
/// manifest of loci's.
Manifest readManifest(const std::filesystem::path& file);

}  // namespace loci
