/// @file base64.hpp
/// @brief Base64 (RFC 4648, with padding) through OpenSSL's EVP_EncodeBlock: the pictures an
/// SVG figure embeds as data: URLs.
#pragma once

#include <string>
#include <string_view>

namespace loci {

std::string base64(std::string_view bytes);

}  // namespace loci
