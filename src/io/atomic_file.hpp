/// @file atomic_file.hpp
/// @brief Writing a file so that it is either whole or absent: a temporary name in the same
/// directory, then rename(2).
#pragma once

#include <filesystem>
#include <string_view>

namespace loci {

/// Writes `bytes` to `target` atomically; the old file, if any, stays as it was until the new
/// one is complete. Throws std::runtime_error naming the file on failure (nothing is left).
void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes);

}  // namespace loci
