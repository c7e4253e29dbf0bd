/// @file png_chunks.cpp
#include "io/png_chunks.hpp"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/input_error.hpp"

namespace loci {

/// A PNG file's chunks (type, data), every one checked: the signature, each chunk whole within
/// the file with its CRC-32, IHDR first, IEND last. Throws InputError naming the file, so that
/// a truncated or damaged PNG (a figure copied half-way) never reaches libpng through VTK, whose
/// reader does not survive one.
std::vector<std::pair<std::string, std::string>> pngChunks(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be opened for reading");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string bytes = text.str();
  if (bytes.size() < 8 || std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) != 0)
    throw InputError(file.string() + ": not a PNG file");
  const auto damaged = [&](const std::string& why) {
    return InputError(file.string() + ": a damaged PNG file (" + why + ")");
  };
  const auto word = [&](std::size_t at) {
    return (std::uint32_t{static_cast<unsigned char>(bytes[at])} << 24) |
           (std::uint32_t{static_cast<unsigned char>(bytes[at + 1])} << 16) |
           (std::uint32_t{static_cast<unsigned char>(bytes[at + 2])} << 8) |
           std::uint32_t{static_cast<unsigned char>(bytes[at + 3])};
  };
  std::vector<std::pair<std::string, std::string>> chunks;
  for (std::size_t at = 8; !(chunks.size() && chunks.back().first == "IEND");) {
    if (at + 12 > bytes.size()) throw damaged("it ends inside a chunk: truncated");
    const std::uint32_t length = word(at);
    if (length > bytes.size() - at - 12) throw damaged("it ends inside a chunk: truncated");
    const std::string type = bytes.substr(at + 4, 4);
    const auto* typeAndData = reinterpret_cast<const Bytef*>(bytes.data() + at + 4);
    if (crc32(0, typeAndData, 4 + length) != word(at + 8 + length))
      throw damaged("chunk " + std::to_string(chunks.size() + 1) + " fails its CRC");
    if (chunks.empty() && type != "IHDR") throw damaged("its first chunk is not IHDR");
    chunks.emplace_back(type, bytes.substr(at + 8, length));
    at += 12 + length;
  }
  return chunks;
}

namespace {

/// Latin-1 text (PNG's tEXt) as UTF-8.
std::string utf8FromLatin1(const std::string& latin1) {
  std::string out;
  for (const char ch : latin1) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x80) {
      out += ch;
    } else {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

}  // namespace

Provenance readPngText(const std::filesystem::path& file) {
  Provenance text;
  for (const auto& [type, data] : pngChunks(file)) {
    if (type != "tEXt") continue;
    const std::size_t nul = data.find('\0');
    if (nul == std::string::npos) continue;  // not a text chunk as the standard has it
    text.push_back({utf8FromLatin1(data.substr(0, nul)), utf8FromLatin1(data.substr(nul + 1))});
  }
  return text;
}

}  // namespace loci
