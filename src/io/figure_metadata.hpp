/// @file figure_metadata.hpp
/// @brief Reading back a figure's provenance (figure/provenance.hpp) from the file loci wrote:
/// a PNG's text chunks, a PDF's document information, an SVG's metadata.
#pragma once

#include <filesystem>

#include "figure/provenance.hpp"

namespace loci {

/// The provenance a figure file carries, told by the file's first bytes (not its name):
/// Software first, then by key. Throws
/// InputError naming the file when it is missing, not a PNG, PDF or SVG, or one without loci's
/// provenance.
Provenance readFigureProvenance(const std::filesystem::path& file);

}  // namespace loci
