/// @file sha256.hpp
/// @brief SHA-256 digests, in lower-case hex, through OpenSSL's libcrypto: of scene files for a
/// figure's provenance, and of output files for a batch's manifest.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace loci {

/// The SHA-256 of `bytes`, 64 lower-case hex digits.
std::string sha256Hex(std::string_view bytes);

/// The SHA-256 of a file's contents. Throws std::runtime_error naming the file when it cannot
/// be read.
std::string sha256OfFile(const std::filesystem::path& file);

}  // namespace loci
