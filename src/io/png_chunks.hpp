/// @file png_chunks.hpp
/// @brief A PNG file's chunks, each checked (length, CRC-32, IHDR first, IEND last), and its
/// text chunks (tEXt) as UTF-8: what `loci info` reads of a figure, with no image decoder, and
/// what render/png_image.cpp checks before VTK decodes a PNG.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "figure/provenance.hpp"

namespace loci {

/// The chunks (type, data) of a PNG file, every one checked: the signature, each chunk whole
/// within the file with its CRC-32, IHDR first, IEND last. Throws InputError naming the file
/// when it is missing, unreadable, not a PNG, truncated or damaged.
std::vector<std::pair<std::string, std::string>> pngChunks(const std::filesystem::path& file);

/// The text chunks (tEXt) of a PNG, in file order, as UTF-8. Throws InputError naming the file
/// when it is missing, unreadable, not a PNG, or truncated or damaged (a chunk cut short or
/// failing its CRC).
Provenance readPngText(const std::filesystem::path& file);

}  // namespace loci
