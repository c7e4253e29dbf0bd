/// @file provenance.hpp
/// @brief What made a figure, as key–value pairs that every figure file carries (PNG text
/// chunks, PDF and SVG metadata) and `loci info` prints: loci's version, the scene file and its
/// SHA-256, the manipulator (and its file's SHA-256), the parametrisation, the sampling, the image
/// size, and each path CSV a panel reads with its SHA-256 (`loci.panels[K].path`,
/// `loci.panels[K].path.sha256`): every file the figure reads is named with its digest. Printable
/// ASCII only (PNG's tEXt chunks are Latin-1; a file name's other bytes are written \xNN, and a
/// backslash \x5C), and nothing that changes from run to run (no time, no absolute path):
/// rendering a scene again gives the same bytes.
#pragma once

#include <string>
#include <vector>

#include "figure/scene.hpp"

namespace loci {

struct ProvenanceEntry {
  std::string key;  ///< "loci.scene.sha256"; 1–79 printable characters, as PNG keywords are
  std::string value;
  bool operator==(const ProvenanceEntry&) const = default;
};

using Provenance = std::vector<ProvenanceEntry>;

/// The key every loci figure carries first: "Software", "loci VERSION".
inline constexpr const char* kSoftwareKey = "Software";

/// The provenance of the figure of `scene`, in a fixed order.
Provenance provenanceOf(const Scene& scene);

/// Whether `entries` are a loci figure's provenance (its Software entry names loci, and its
/// scene's digest is there).
bool isLociProvenance(const Provenance& entries);

}  // namespace loci
