/// @file figure_metadata.cpp
#include "io/figure_metadata.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "io/input_error.hpp"
#include "io/png_chunks.hpp"

namespace loci {
namespace {

std::string contents(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A code point as UTF-8.
void appendUtf8(std::string& out, unsigned int c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

/// The string value of `key` in a PDF's document information (a literal string with its
/// escapes, or UTF-16BE in hex), as UTF-8; nullopt when the key is not there.
std::optional<std::string> pdfInfoString(const std::string& pdf, const std::string& key) {
  std::size_t at = pdf.rfind("/" + key);  // the last update's
  if (at == std::string::npos) return std::nullopt;
  at += key.size() + 1;
  while (at < pdf.size() && std::isspace(static_cast<unsigned char>(pdf[at]))) ++at;
  std::string out;
  if (at < pdf.size() && pdf[at] == '(') {
    int depth = 1;
    for (++at; at < pdf.size(); ++at) {
      const char ch = pdf[at];
      if (ch == '\\' && at + 1 < pdf.size()) {
        const char e = pdf[++at];
        if (e >= '0' && e <= '7') {
          int value = 0;
          for (int n = 0; n < 3 && at < pdf.size() && pdf[at] >= '0' && pdf[at] <= '7'; ++n, ++at)
            value = 8 * value + (pdf[at] - '0');
          --at;
          out += static_cast<char>(value);
        } else if (e == 'n') {
          out += '\n';
        } else if (e == 'r') {
          out += '\r';
        } else if (e == 't') {
          out += '\t';
        } else if (e != '\n' && e != '\r') {
          out += e;  // \( \) \\ stand for themselves; a backslash before a newline joins lines
        }
        continue;
      }
      if (ch == '(') ++depth;
      if (ch == ')' && --depth == 0) return out;
      out += ch;
    }
    return std::nullopt;
  }
  if (at < pdf.size() && pdf[at] == '<') {
    std::string bytes;
    for (++at; at + 1 < pdf.size() && std::isxdigit(static_cast<unsigned char>(pdf[at])) &&
               std::isxdigit(static_cast<unsigned char>(pdf[at + 1]));
         at += 2)
      bytes += static_cast<char>(std::stoi(pdf.substr(at, 2), nullptr, 16));
    if (bytes.rfind("\xFE\xFF", 0) != 0) return bytes;
    for (std::size_t k = 2; k + 1 < bytes.size(); k += 2) {
      unsigned int c =
          (static_cast<unsigned char>(bytes[k]) << 8) | static_cast<unsigned char>(bytes[k + 1]);
      if (c >= 0xD800 && c < 0xDC00 && k + 3 < bytes.size()) {
        const unsigned int low = (static_cast<unsigned char>(bytes[k + 2]) << 8) |
                                 static_cast<unsigned char>(bytes[k + 3]);
        c = 0x10000 + ((c - 0xD800) << 10) + (low - 0xDC00);
        k += 2;
      }
      appendUtf8(out, c);
    }
    return out;
  }
  return std::nullopt;
}

/// A PDF's provenance: the JSON object loci writes as its Keywords.
Provenance pdfProvenance(const std::filesystem::path& file) {
  const std::optional<std::string> keywords = pdfInfoString(contents(file), "Keywords");
  Provenance found;
  if (!keywords) return found;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(*keywords, nullptr, false);
  if (!j.is_object()) return found;
  for (const auto& [key, value] : j.items())
    if (value.is_string()) found.push_back({key, value.get<std::string>()});
  return found;
}

std::string unescapedXml(std::string text) {
  for (const auto& [entity, ch] :
       {std::pair{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}})
    for (std::size_t at = 0; (at = text.find(entity, at)) != std::string::npos; ++at)
      text.replace(at, std::string(entity).size(), ch);
  return text;
}

/// An SVG's provenance: the <loci:entry key="…" value="…"/> elements of its metadata.
Provenance svgProvenance(const std::filesystem::path& file) {
  const std::string svg = contents(file);
  const std::size_t end = svg.find("</metadata>");
  Provenance found;
  if (end == std::string::npos) return found;
  const std::string open = "<loci:entry key=\"", middle = "\" value=\"";
  for (std::size_t at = svg.find(open); at < end; at = svg.find(open, at + 1)) {
    const std::size_t key = at + open.size(), split = svg.find(middle, key);
    if (split == std::string::npos || split > end) break;
    const std::size_t value = split + middle.size(), close = svg.find('"', value);
    if (close == std::string::npos || close > end) break;
    found.push_back({unescapedXml(svg.substr(key, split - key)),
                     unescapedXml(svg.substr(value, close - value))});
  }
  return found;
}

}  // namespace

Provenance readFigureProvenance(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(file.string() + ": is a directory, not a figure");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be opened for reading");
  std::string head(256, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  Provenance found;
  std::string format;
  if (head.rfind("\x89PNG\r\n\x1a\n", 0) == 0) {
    format = "PNG";
    found = readPngText(file);
  } else if (head.rfind("%PDF-", 0) == 0) {
    format = "PDF";
    found = pdfProvenance(file);
  } else if (head.rfind("<?xml", 0) == 0 && head.find("<svg") != std::string::npos) {
    format = "SVG";
    found = svgProvenance(file);
  } else {
    throw InputError(file.string() + ": not a figure (loci's figures are PNG, PDF and SVG files)");
  }
  // One order for every format (a PNG reader gives its chunks sorted): Software, then by key.
  std::stable_sort(
      found.begin(), found.end(), [](const ProvenanceEntry& a, const ProvenanceEntry& b) {
        return std::pair(a.key != kSoftwareKey, a.key) < std::pair(b.key != kSoftwareKey, b.key);
      });
  if (!isLociProvenance(found))
    throw InputError(file.string() + ": a " + format +
                     " without loci's provenance (it was not written by loci render)");
  return found;
}

}  // namespace loci
