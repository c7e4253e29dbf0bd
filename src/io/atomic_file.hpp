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

/// Removes the temporary file a writeFileAtomically of this process has open, if any.
/// Async-signal-safe: for SIGINT and SIGTERM handlers.
void removePendingTemporary() noexcept;

/// The temporary name writeFileAtomically uses for `target`, less its 6 random characters:
/// DIR/.NAME.png. (for removing what a killed run left).
std::string temporaryPrefix(const std::filesystem::path& target);

}  // namespace loci
